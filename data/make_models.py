#!/usr/bin/env python3
"""Writes the models LabLight makes itself into data/models (run from anywhere)."""
import math
import pathlib

MODELS = pathlib.Path(__file__).resolve().parent / "models"


def sphere(name, radius=1.0, slices=48, stacks=24, kd=(1.0, 0.55, 0.2)):
    """A UV sphere with positions, normals and texture coordinates, and its MTL."""
    lines = [f"# {name}: UV sphere, radius {radius}, made by make_models.py",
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
            quad = (a, b, b + 1, a + 1)
            lines.append("f " + " ".join(f"{k}/{k}/{k}" for k in quad))
    (MODELS / f"{name}.obj").write_text("\n".join(lines) + "\n")
    (MODELS / f"{name}.mtl").write_text(
        f"newmtl {name}\nKd {kd[0]} {kd[1]} {kd[2]}\nKs 1 1 1\nNs 32\nd 1\n")


if __name__ == "__main__":
    MODELS.mkdir(exist_ok=True)
    sphere("sphere")
