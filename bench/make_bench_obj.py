#!/usr/bin/env python3
"""Writes the benchmark's OBJ: a wavy grid of 2 * SIDE^2 triangles with vt and vn, its four
quadrants in four materials, each with a diffuse map (grid.mtl and grid_quadrantN.png
beside it). Deterministic: the same SIDE gives the same bytes.
usage: make_bench_obj.py [FILE.obj] [SIDE] (default grid.obj, 708: 1,002,528 triangles)"""
import math
import os
import struct
import sys
import zlib

COLOURS = [(0.8, 0.2, 0.2), (0.2, 0.8, 0.2), (0.2, 0.2, 0.8), (0.8, 0.8, 0.2)]


def write_png(path, size, colour):
    """A size x size RGB checkerboard of `colour` and its half, as an 8-bit PNG."""
    light = bytes(round(255 * c) for c in colour)
    dark = bytes(round(127 * c) for c in colour)
    rows = b"".join(
        b"\0" + b"".join(light if (x // 8 + y // 8) % 2 == 0 else dark for x in range(size)) for y in range(size)
    )

    def chunk(kind, data):
        return struct.pack(">I", len(data)) + kind + data + struct.pack(">I", zlib.crc32(kind + data))

    header = struct.pack(">IIBBBBB", size, size, 8, 2, 0, 0, 0)
    with open(path, "wb") as out:
        out.write(b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", header) + chunk(b"IDAT", zlib.compress(rows, 9)) +
                  chunk(b"IEND", b""))


def main():
    path = sys.argv[1] if len(sys.argv) > 1 else "grid.obj"
    side = int(sys.argv[2]) if len(sys.argv) > 2 else 708
    folder = os.path.dirname(os.path.abspath(path))
    os.makedirs(folder, exist_ok=True)
    stem = os.path.splitext(os.path.basename(path))[0]
    mtl = stem + ".mtl"
    with open(os.path.join(folder, mtl), "w") as out:
        for i, kd in enumerate(COLOURS):
            texture = f"{stem}_quadrant{i}.png"
            write_png(os.path.join(folder, texture), 64, kd)
            out.write(f"newmtl quadrant{i}\nKd {kd[0]} {kd[1]} {kd[2]}\nKs 0.5 0.5 0.5\nNs 64\nmap_Kd {texture}\n\n")
    n = side + 1
    with open(path, "w") as out:
        write = out.write  # streamed: a 4M-triangle file is 420 MB
        write(f"mtllib {mtl}\no grid\n")
        for j in range(n):
            for i in range(n):
                x, y = i / side, j / side
                z = 0.05 * math.sin(8 * x) * math.cos(8 * y)
                write(f"v {x:.6f} {y:.6f} {z:.6f}\n")
        for j in range(n):
            for i in range(n):
                write(f"vt {i / side:.6f} {j / side:.6f}\n")
        for j in range(n):
            for i in range(n):
                x, y = i / side, j / side
                dx = 0.4 * math.cos(8 * x) * math.cos(8 * y)
                dy = -0.4 * math.sin(8 * x) * math.sin(8 * y)
                length = math.sqrt(dx * dx + dy * dy + 1)
                write(f"vn {-dx / length:.6f} {-dy / length:.6f} {1 / length:.6f}\n")
        half = side // 2
        for quadrant in range(4):
            write(f"g quadrant{quadrant}\nusemtl quadrant{quadrant}\n")
            for j in range(side):
                for i in range(side):
                    if (i >= half) + 2 * (j >= half) != quadrant:
                        continue
                    a = j * n + i + 1
                    b, c, d = a + 1, a + n + 1, a + n
                    write(f"f {a}/{a}/{a} {b}/{b}/{b} {c}/{c}/{c}\nf {a}/{a}/{a} {c}/{c}/{c} {d}/{d}/{d}\n")
    print(f"{path}: {2 * side * side} triangles, {n * n} vertices")


if __name__ == "__main__":
    main()
