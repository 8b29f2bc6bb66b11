#!/usr/bin/env python3
"""Writes the benchmark's OBJ: a wavy grid of at least 1M triangles with vt and vn,
its four quadrants in four materials (grid.mtl beside it)."""
import math
import os
import sys


def main():
    path = sys.argv[1] if len(sys.argv) > 1 else "grid.obj"
    side = int(sys.argv[2]) if len(sys.argv) > 2 else 708  # 2 * 708^2 = 1,002,528 triangles
    folder = os.path.dirname(os.path.abspath(path))
    os.makedirs(folder, exist_ok=True)
    mtl = os.path.splitext(os.path.basename(path))[0] + ".mtl"
    with open(os.path.join(folder, mtl), "w") as out:
        for i, kd in enumerate(["0.8 0.2 0.2", "0.2 0.8 0.2", "0.2 0.2 0.8", "0.8 0.8 0.2"]):
            out.write(f"newmtl quadrant{i}\nKd {kd}\nKs 0.5 0.5 0.5\nNs 64\n\n")
    n = side + 1
    lines = [f"mtllib {mtl}\no grid\n"]
    for j in range(n):
        for i in range(n):
            x, y = i / side, j / side
            z = 0.05 * math.sin(8 * x) * math.cos(8 * y)
            lines.append(f"v {x:.6f} {y:.6f} {z:.6f}\n")
    for j in range(n):
        for i in range(n):
            lines.append(f"vt {i / side:.6f} {j / side:.6f}\n")
    for j in range(n):
        for i in range(n):
            x, y = i / side, j / side
            dx = 0.4 * math.cos(8 * x) * math.cos(8 * y)
            dy = -0.4 * math.sin(8 * x) * math.sin(8 * y)
            length = math.sqrt(dx * dx + dy * dy + 1)
            lines.append(f"vn {-dx / length:.6f} {-dy / length:.6f} {1 / length:.6f}\n")
    half = side // 2
    for quadrant in range(4):
        lines.append(f"g quadrant{quadrant}\nusemtl quadrant{quadrant}\n")
        for j in range(side):
            for i in range(side):
                if (i >= half) + 2 * (j >= half) != quadrant:
                    continue
                a = j * n + i + 1
                b, c, d = a + 1, a + n + 1, a + n
                lines.append(f"f {a}/{a}/{a} {b}/{b}/{b} {c}/{c}/{c}\nf {a}/{a}/{a} {c}/{c}/{c} {d}/{d}/{d}\n")
    with open(path, "w") as out:
        out.writelines(lines)
    print(f"{path}: {2 * side * side} triangles, {n * n} vertices")


if __name__ == "__main__":
    main()
