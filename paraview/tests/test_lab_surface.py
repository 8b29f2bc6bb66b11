"""Lab Surface against the lighting contract: the known quad (lab_quad.py) under one
attenuated point light, every interior pixel against lab_lighting_reference.py, through
both shading models and both colour spaces; then a light's AttenuationValues dims each
pixel by the contract's 1 / (Kc + Kl d + Kq d^2). Usage: pvbatch test_lab_surface.py OUTDIR"""
import math
import os
import sys

import lab_quad

# 8-bit output rounds by up to 1/510 and the GPU's float arithmetic adds well under 1/255;
# the 1% left for more is the pixels where VTK's interpolated normal and position differ
# from the exact quad's the most (its two triangles' diagonal). A wrong term (ambient not
# attenuated, Phong for Blinn-Phong, a colour not decoded) moves most pixels by far more.
TOLERANCE = 3.0
SHARE = 0.99
OUTPUT_DIR = sys.argv[1] if len(sys.argv) > 1 else "."
KD = (0.8, 0.5, 0.3)
KS = (1.0, 0.9, 0.8)
NS = 300  # above vtkProperty's 128: the lab's Ns is kept beside SpecularPower
LIGHT = dict(position=(0.3, 0.2, 1.0), attenuation=(1.0, 0.35, 0.44), colour=(1.0, 0.95, 0.9),
             ambient=0.3, specular=0.8)  # strengths other than the defaults: the light's own are used

failures = []


def share_within(name, pixels, expected_at):
    """The share of interior pixels within TOLERANCE of expected_at(x, y, p); one line of failure."""
    good, total, worst = 0, 0, 0.0
    for x, y, p in lab_quad.interior_points():
        error = max(abs(g - e) for g, e in zip(pixels[y, x], expected_at(x, y, p)))
        worst = max(worst, error)
        good += error <= TOLERANCE
        total += 1
    share = good / total
    print("%s: %.4f of %d pixels within %g/255 (worst %.1f)" % (name, share, total, TOLERANCE, worst))
    if share < SHARE:
        failures.append("%s: only %.4f of the pixels within %g/255 (worst %.1f)" % (name, share, TOLERANCE, worst))


view, display = lab_quad.quad_view()
display.DiffuseColor = list(KD)
display.Diffuse = 1.0
display.SpecularColor = list(KS)
display.Specular = 1.0
display.SpecularPower = NS
light = lab_quad.point_light(view, **LIGHT)
eye_lights = [lab_quad.eye_point_light(**LIGHT)]
for model in ("Blinn-Phong", "Phong"):
    for space in ("Linear", "sRGB"):
        display.LabShadingModel = model
        display.LabColorSpace = space
        name = "%s, %s" % (model, space)
        pixels = lab_quad.grab(view, os.path.join(OUTPUT_DIR, "lab_surface_%s_%s.png" % (model, space)))
        share_within(name, pixels, lambda x, y, p: lab_quad.expected_colour(
            p, KD, KS, NS, eye_lights, model == "Phong", space == "sRGB"))

# Attenuation: diffuse and ambient alone (Ks 0), under 1 everywhere so that nothing clamps.
display.LabShadingModel = "Blinn-Phong"
display.LabColorSpace = "Linear"
display.Specular = 0.0
display.DiffuseColor = [0.5, 0.5, 0.5]
light.AttenuationValues = [1, 0, 0]
light.DiffuseColor = [1, 1, 1]
unattenuated = lab_quad.grab(view, os.path.join(OUTPUT_DIR, "lab_surface_unattenuated.png"))
kc, kl, kq = 1.0, 0.5, 0.25
light.AttenuationValues = [kc, kl, kq]
attenuated = lab_quad.grab(view, os.path.join(OUTPUT_DIR, "lab_surface_attenuated.png"))
position = LIGHT["position"]


def dimmed(x, y, p):
    d = math.dist(p, (position[0], position[1], position[2] - lab_quad.EYE_Z))
    return unattenuated[y, x] / (kc + kl * d + kq * d * d)


share_within("AttenuationValues %g %g %g" % (kc, kl, kq), attenuated, dimmed)
if unattenuated.mean() < 60:
    failures.append("the unattenuated quad is too dark to compare (mean %.1f)" % unattenuated.mean())

# An exception, not sys.exit: pvbatch then still closes its views before the X connection.
if failures:
    raise AssertionError("test_lab_surface: " + "; ".join(failures))
