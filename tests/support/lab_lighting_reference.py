"""The lab's lighting contract (shared/lab8-lighting.md) in eye space, in plain Python, for
the tests that have no C++ of the library: the Python module's (tests/package) and the
ParaView plugin's (paraview/tests). A twin of tests/support/LabLightingReference.cxx; the
formula is its own.
"""
import math


def sub(a, b):
    return [x - y for x, y in zip(a, b)]


def dot(a, b):
    return sum(x * y for x, y in zip(a, b))


def normalize(a):
    length = math.sqrt(dot(a, a))
    return [x / length for x in a]


def shade(p, n, kd, ks, ns, lights, phong):
    """lights: (L or None for a point light, eye-space Q, (Kc, Kl, Kq), C, a, s)."""
    v = normalize([-x for x in p])
    shininess = min(max(ns, 1.0), 1000.0)
    colour = [0.0, 0.0, 0.0]
    for direction, q, (kc, kl, kq), c, a, s in lights:
        if direction is not None:
            l, att = normalize([-x for x in direction]), 1.0
        else:
            to_light = sub(q, p)
            d = math.sqrt(dot(to_light, to_light))
            l, att = normalize(to_light), 1.0 / (kc + kl * d + kq * d * d)
        if phong:
            r = sub([2 * dot(n, l) * x for x in n], l)  # reflect(-L, N)
            k = max(dot(r, v), 0.0) ** shininess
        else:
            k = max(dot(n, normalize([x + y for x, y in zip(l, v)])), 0.0) ** shininess
        diffuse = a + max(dot(n, l), 0.0)
        for i in range(3):
            colour[i] += att * c[i] * (diffuse * kd[i] + s * k * ks[i])
    return [min(x, 1.0) for x in colour]


def srgb_decode(c):
    """sRGB's transfer function to linear, one channel in [0, 1] (the srgb colour space)."""
    return c / 12.92 if c <= 0.04045 else ((c + 0.055) / 1.055) ** 2.4


def srgb_encode(c):
    """Linear to sRGB, one channel in [0, 1]."""
    return c * 12.92 if c <= 0.0031308 else 1.055 * c ** (1 / 2.4) - 0.055

