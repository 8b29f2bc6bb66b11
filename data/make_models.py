#!/usr/bin/env python3
"""Writes the models and textures LabLight makes itself into data/models.

Run from anywhere: python3 data/make_models.py. Output is deterministic, and committed.
"""
import math
import pathlib
import random
import struct
import zlib

MODELS = pathlib.Path(__file__).resolve().parent / "models"


def write_png(path, width, height, pixel, alpha=False):
    """An 8-bit RGB (or RGBA) PNG; pixel(x, y) gives (r, g, b[, a]) in 0..1, row 0 at the top."""
    rows = bytearray()
    for y in range(height):
        rows.append(0)
        for x in range(width):
            rows.extend(max(0, min(255, round(c * 255))) for c in pixel(x, y))

    def chunk(kind, data):
        return struct.pack(">I", len(data)) + kind + data + struct.pack(">I", zlib.crc32(kind + data))

    header = struct.pack(">IIBBBBB", width, height, 8, 6 if alpha else 2, 0, 0, 0)
    path.write_bytes(b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", header)
                     + chunk(b"IDAT", zlib.compress(bytes(rows), 9)) + chunk(b"IEND", b""))


def write_mtl(name, materials):
    lines = [f"# {name}.mtl, made by make_models.py"]
    for material, keys in materials.items():
        lines.append(f"newmtl {material}")
        lines += [f"{key} {value}" for key, value in keys.items()]
    (MODELS / f"{name}.mtl").write_text("\n".join(lines) + "\n")


def sphere(name, radius=1.0, slices=48, stacks=24, kd="1 0.55 0.2"):
    """A UV sphere with positions, normals and texture coordinates: a flat base colour."""
    lines = [f"# {name}.obj: UV sphere, radius {radius}, made by make_models.py",
             f"mtllib {name}.mtl", f"o {name}"]
    for j in range(stacks + 1):
        theta = math.pi * j / stacks
        for i in range(slices + 1):
            phi = 2 * math.pi * i / slices
            n = (math.sin(theta) * math.cos(phi), math.cos(theta), -math.sin(theta) * math.sin(phi))
            lines.append("v %.6f %.6f %.6f" % tuple(radius * c for c in n))
            lines.append("vn %.6f %.6f %.6f" % n)
            lines.append("vt %.6f %.6f" % (i / slices, 1 - j / stacks))
    lines.append(f"usemtl {name}")
    row = slices + 1
    for j in range(stacks):
        for i in range(slices):
            a, b = j * row + i + 1, (j + 1) * row + i + 1
            lines.append("f " + " ".join(f"{k}/{k}/{k}" for k in (a, b, b + 1, a + 1)))
    (MODELS / f"{name}.obj").write_text("\n".join(lines) + "\n")
    write_mtl(name, {name: {"Kd": kd, "Ks": "1 1 1", "Ns": 32, "d": 1}})


RIM = 0.14  # the crate's metal rim, as a fraction of a face's side


def crate_texel(u, v, rng_row):
    """(diffuse, specular) of the crate face at (u, v) in 0..1."""
    if min(u, v, 1 - u, 1 - v) < RIM:
        edge = min(u, v, 1 - u, 1 - v) / RIM
        shade = 0.42 + 0.22 * edge  # brushed metal, darker at the very edge
        return (shade, shade, shade * 1.05), (1.0, 1.0, 1.0)
    plank = int((v - RIM) / ((1 - 2 * RIM) / 4))  # four horizontal planks
    grain = 0.5 + 0.5 * math.sin(u * 60 + rng_row[plank] * 6 + 3 * math.sin(v * 25))
    light = 0.78 + 0.1 * rng_row[plank] + 0.08 * grain
    seam = abs(((v - RIM) / ((1 - 2 * RIM) / 4)) % 1 - 0.5) > 0.47
    light *= 0.55 if seam else 1.0
    return (0.62 * light, 0.42 * light, 0.22 * light), (0.06, 0.06, 0.06)


def crate_maps(size=256):
    """crate_diffuse.png and crate_specular.png: wooden planks in a shiny metal rim."""
    rng = random.Random(8)
    rng_row = [rng.random() for _ in range(4)]
    texels = [[crate_texel((x + 0.5) / size, (y + 0.5) / size, rng_row) for x in range(size)]
              for y in range(size)]
    write_png(MODELS / "crate_diffuse.png", size, size, lambda x, y: texels[y][x][0])
    write_png(MODELS / "crate_specular.png", size, size, lambda x, y: texels[y][x][1])


def smoothstep(a, b, x):
    t = max(0.0, min(1.0, (x - a) / (b - a)))
    return t * t * (3 - 2 * t)


def crate_height(u, v):
    """The crate face's relief at (u, v), in millimetres: a raised rim with a bevel, and a
    groove at each seam between planks (where crate_texel darkens them)."""
    edge = min(u, v, 1 - u, 1 - v)
    rim = 6 * (1 - smoothstep(RIM - 0.03, RIM, edge))
    f = ((v - RIM) / ((1 - 2 * RIM) / 4)) % 1
    groove = -4 * (1 - smoothstep(0.0, 0.05, min(f, 1 - f))) if edge >= RIM else 0
    return rim + groove


def crate_normal_map(size=256):
    """crate_normal.png: the tangent-space normals of crate_height (x along u, y along the
    texture's v, upwards), for a face 1 m across."""
    def height(x, y):  # image rows go down, the texture's v up
        return crate_height((x + 0.5) / size, 1 - (y + 0.5) / size) / 1000

    def normal(x, y):
        step = 1 / size
        du = (height(min(x + 1, size - 1), y) - height(max(x - 1, 0), y)) / (2 * step)
        dv = (height(x, max(y - 1, 0)) - height(x, min(y + 1, size - 1))) / (2 * step)
        n = (-du, -dv, 1.0)
        length = math.sqrt(sum(c * c for c in n))
        return tuple(0.5 + 0.5 * c / length for c in n)

    write_png(MODELS / "crate_normal.png", size, size, normal)


def fence_map(size=128):
    """fence.png: a diagonal lattice of weathered slats, transparent (alpha 0) between them."""
    def texel(x, y):
        u, v = (x + 0.5) / size, (y + 0.5) / size
        a, b = (u + v) * 4 % 1, (u - v) * 4 % 1
        slat = min(a, 1 - a) < 0.09 or min(b, 1 - b) < 0.09
        frame = min(u, v, 1 - u, 1 - v) < 0.05
        tone = 0.55 + 0.1 * math.sin(40 * u + 13 * v)
        return (tone, 0.8 * tone, 0.6 * tone, 1.0 if slat or frame else 0.0)

    write_png(MODELS / "fence.png", size, size, texel, alpha=True)


def fence(name="fence", width=4.0, height=2.0):
    """A vertical lattice fence at z = 0 facing +z, from y = 0 up: a cut-out of fence.png."""
    w = width / 2
    lines = [f"# {name}.obj: a {width:g} x {height:g} cut-out fence at z = 0, made by make_models.py",
             f"mtllib {name}.mtl", f"o {name}",
             f"v {-w} 0 0", f"v {w} 0 0", f"v {w} {height} 0", f"v {-w} {height} 0",
             "vt 0 0", f"vt {width / height:g} 0", f"vt {width / height:g} 1", "vt 0 1", "vn 0 0 1",
             f"usemtl {name}", "f 1/1/1 2/2/1 3/3/1 4/4/1"]
    (MODELS / f"{name}.obj").write_text("\n".join(lines) + "\n")
    write_mtl(name, {name: {"Kd": "1 1 1", "Ks": "0.1 0.1 0.1", "Ns": 8, "d": 1, "map_Kd": "fence.png"}})


def crate(name, material):
    """A unit crate standing on y = 0, with one material (MTL keys)."""
    faces = [  # (normal, u axis, v axis), each face spans its square
        ((0, 0, 1), (1, 0, 0), (0, 1, 0)), ((0, 0, -1), (-1, 0, 0), (0, 1, 0)),
        ((1, 0, 0), (0, 0, -1), (0, 1, 0)), ((-1, 0, 0), (0, 0, 1), (0, 1, 0)),
        ((0, 1, 0), (1, 0, 0), (0, 0, -1)), ((0, -1, 0), (1, 0, 0), (0, 0, 1))]
    lines = [f"# {name}.obj: a unit crate standing on y = 0, made by make_models.py",
             f"mtllib {name}.mtl", f"o {name}", "vt 0 0", "vt 1 0", "vt 1 1", "vt 0 1"]
    for n, a, b in faces:
        centre = [0.5 * c for c in n]
        for su, sv in ((-1, -1), (1, -1), (1, 1), (-1, 1)):
            p = [centre[k] + 0.5 * su * a[k] + 0.5 * sv * b[k] for k in range(3)]
            lines.append("v %g %g %g" % (p[0], p[1] + 0.5, p[2]))
        lines.append("vn %g %g %g" % n)
    lines.append(f"usemtl {name}")
    for f in range(6):
        lines.append("f " + " ".join(f"{4 * f + k + 1}/{k + 1}/{f + 1}" for k in range(4)))
    (MODELS / f"{name}.obj").write_text("\n".join(lines) + "\n")
    write_mtl(name, {name: material})


def ground(name="ground", half=12.0, tiles=12, size=128):
    """A square ground plane at y = 0 facing up, its stone tile map repeated `tiles` times."""
    rng = random.Random(3)
    tone = [[0.42 + 0.1 * rng.random() for _ in range(2)] for _ in range(2)]

    def stone(x, y):
        u, v = x / size, y / size
        if min(u % 0.5, v % 0.5) < 0.02:
            return (0.18, 0.18, 0.2)  # mortar between four stones per tile
        t = tone[int(v * 2)][int(u * 2)]
        return (t, t * 0.97, t * 0.92)

    write_png(MODELS / f"{name}_diffuse.png", size, size, stone)
    lines = [f"# {name}.obj: a {2 * half:g} x {2 * half:g} ground plane at y = 0, made by make_models.py",
             f"mtllib {name}.mtl", f"o {name}",
             f"v {-half} 0 {half}", f"v {half} 0 {half}", f"v {half} 0 {-half}", f"v {-half} 0 {-half}",
             "vt 0 0", f"vt {tiles} 0", f"vt {tiles} {tiles}", f"vt 0 {tiles}", "vn 0 1 0",
             f"usemtl {name}", "f 1/1/1 2/2/1 3/3/1 4/4/1"]
    (MODELS / f"{name}.obj").write_text("\n".join(lines) + "\n")
    write_mtl(name, {name: {"Kd": "1 1 1", "Ks": "0.15 0.15 0.15", "Ns": 16, "d": 1,
                            "map_Kd": f"{name}_diffuse.png"}})


def plane(name, half=5.0, kd="0.1 0.1 0.12", ns=2):
    """A plain square at y = 0 facing up, of low shininess: where Phong and Blinn-Phong part."""
    lines = [f"# {name}.obj: a {2 * half:g} x {2 * half:g} plane at y = 0, made by make_models.py",
             f"mtllib {name}.mtl", f"o {name}",
             f"v {-half} 0 {half}", f"v {half} 0 {half}", f"v {half} 0 {-half}", f"v {-half} 0 {-half}",
             "vn 0 1 0", f"usemtl {name}", "f 1//1 2//1 3//1 4//1"]
    (MODELS / f"{name}.obj").write_text("\n".join(lines) + "\n")
    write_mtl(name, {name: {"Kd": kd, "Ks": "1 1 1", "Ns": ns, "d": 1}})


if __name__ == "__main__":
    MODELS.mkdir(exist_ok=True)
    sphere("sphere")
    crate_maps()
    # The lab's figures: flat base colour, diffuse map only, diffuse and specular maps.
    crate("crate_flat", {"Kd": "1 0.5 0.15", "Ks": "1 1 1", "Ns": 16, "d": 1})
    crate("crate_diffuse_only", {"Kd": "1 1 1", "Ks": "1 1 1", "Ns": 16, "d": 1, "map_Kd": "crate_diffuse.png"})
    crate("crate", {"Kd": "1 1 1", "Ks": "1 1 1", "Ns": 16, "d": 1,
                    "map_Kd": "crate_diffuse.png", "map_Ks": "crate_specular.png"})
    # Beyond the lab: a normal map, a cut-out, emission.
    crate_normal_map()
    crate("crate_bumped", {"Kd": "1 1 1", "Ks": "1 1 1", "Ns": 16, "d": 1, "map_Kd": "crate_diffuse.png",
                           "map_Ks": "crate_specular.png", "norm": "crate_normal.png"})
    fence_map()
    fence()
    sphere("lamp", radius=0.25, slices=32, stacks=16, kd="0.1 0.1 0.1")
    write_mtl("lamp", {"lamp": {"Kd": "0.1 0.1 0.1", "Ks": "0.5 0.5 0.5", "Ns": 64, "Ke": "1 0.75 0.35", "d": 1}})
    ground()
    plane("plane")
