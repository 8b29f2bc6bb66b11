#!/usr/bin/env python3
"""Whole-program mutation test: lablight on mutated OBJ, MTL, scene JSON, PNG and JPEG files.

    mutation.py LABLIGHT [--smoke | --seconds S] [--seed N] [--out DIR] [--timeout T]

Each case copies a small textured crate (data/models: crate.obj, crate.mtl and its two PNG
maps; a JPEG map from assimp-testmodels) and a scene naming it into a folder of its own,
mutates one of those files with one class of mutation, and runs `lablight --output` on it
in a child process with DISPLAY unset and a timeout. Any exit by a signal (or code >= 128),
a timeout, or a sanitizer report is a failure: printed, and the case folder kept under
DIR/failures with repro.sh beside it. Exit 1 when anything failed.

--smoke (ctest): a fixed list of cases from seed 1, every file kind with every class of
mutation in turn, about a minute. --seconds S: cases from --seed (default: the time) until
S seconds have passed; a case is named by seed and number, so any one can be made again.
"""
import argparse
import os
import random
import shutil
import struct
import subprocess
import sys
import tempfile
import time
import zlib
from pathlib import Path

SOURCE = Path(__file__).resolve().parents[2]
MODELS = SOURCE / "data" / "models"
JPEG = Path("/usr/share/assimp/models/OBJ/wal67ar_small.jpg")  # assimp-testmodels (packages.txt)
SMOKE_CASES = 46  # two of each file kind and mutation class

# Numbers that have broken parsers: overflow of int and float, NaN, signs, denormals.
HUGE = ["1e999", "-1e999", "99999999", "-99999999", "2147483648", "-2147483649", "4294967296",
        "18446744073709551616", "1e308", "-1e308", "1e-400", "nan", "-nan", "inf", "-0",
        "0", "0x7fffffff", "99999999999999999999999999999999"]
# OBJ lines that carry a number into an index, a count or a group.
HUGE_OBJ_LINES = ["s {n}", "f {n} {n} {n}", "f 1/{n}/1 2/{n}/1 3/{n}/1", "f 1//{n} 2//{n} 3//{n}",
                  "l {n} 1", "p {n}", "v {n} {n} {n}", "vt {n} {n}", "vn {n} {n} {n}", "f -{n} 1 2"]


def scene_text():
    # lab-specular-maps.json's camera and light, with every object the case's own crate.
    return """{
  "version": 1,
  "camera": {"position": [0.4, 2.3, 5.2], "focal_point": [0, 0.55, 0], "view_angle": 32},
  "background": [0.03, 0.03, 0.05],
  "shading": "blinn-phong",
  "lights": [
    {"type": "point", "position": [0.25, 1.5, 2.7], "range": 50, "ambient": 0.1, "specular": 1.0},
    {"type": "directional", "direction": [-0.2, -1.0, -0.3], "color": [1, 1, 1], "ambient": 0.2},
    {"type": "point", "position": [-3, 1, 2], "attenuation": [1.0, 0.09, 0.032], "follow_camera": false}
  ],
  "objects": [
    {"model": "model.obj", "position": [-0.75, 0, 0], "rotation": [0, 25, 0], "scale": 1.0},
    {"scatter": {"model": "model.obj", "count": 4, "seed": 7, "min": [-2, 0, -2], "max": [2, 1, 2],
                 "min_distance": 0.5, "scale": 0.3, "random_yaw": true}}
  ]
}
"""


def base_files(kind):
    """The case's files, name -> bytes, and the lablight argument that reads them."""
    mtl = (MODELS / "crate.mtl").read_text()
    files = {
        "model.obj": (MODELS / "crate.obj").read_bytes().replace(b"mtllib crate.mtl", b"mtllib model.mtl"),
        "diffuse.png": (MODELS / "crate_diffuse.png").read_bytes(),
        "specular.png": (MODELS / "crate_specular.png").read_bytes(),
        "scene.json": scene_text().encode(),
    }
    diffuse = "diffuse.png"
    if kind == "jpg":
        files["diffuse.jpg"] = JPEG.read_bytes()
        diffuse = "diffuse.jpg"
    files["model.mtl"] = (mtl.replace("crate_diffuse.png", diffuse).replace("crate_specular.png", "specular.png")
                          .encode())
    return files


# The file each kind mutates, and the classes of mutation that apply to it.
KINDS = {
    "obj": ("model.obj", ["bitflip", "truncate", "insert", "hugenum"]),
    "mtl": ("model.mtl", ["bitflip", "truncate", "insert", "hugenum"]),
    "scene": ("scene.json", ["bitflip", "truncate", "insert", "hugenum"]),
    "png": ("diffuse.png", ["bitflip", "truncate", "insert", "hugenum", "badcrc"]),
    "jpg": ("diffuse.jpg", ["bitflip", "truncate", "insert", "hugenum", "badlength"]),
}
SCHEDULE = [(kind, mutation) for kind, (_, mutations) in KINDS.items() for mutation in mutations]


def bitflip(data, rng):
    data = bytearray(data)
    for _ in range(rng.choice([1, 1, 2, 4, 8, 32])):
        data[rng.randrange(len(data))] ^= 1 << rng.randrange(8)
    return bytes(data)


def truncate(data, rng):
    return data[:rng.randrange(len(data))]


def insert(data, rng):
    at = rng.randrange(len(data) + 1)
    choice = rng.randrange(4)
    if choice == 0:
        piece = bytes(rng.randrange(256) for _ in range(rng.randint(1, 16)))
    elif choice == 1:  # a stretch of the file itself, repeated
        start = rng.randrange(len(data))
        piece = data[start:start + rng.randint(1, 64)] * rng.randint(1, 50)
    elif choice == 2:
        piece = b"\0" * rng.randint(1, 8)
    else:  # one very long line
        piece = bytes([rng.choice(b"0123456789 ./-ex")]) * rng.randint(1000, 200000)
    return data[:at] + piece + data[at:]


def number_spans(data):
    spans, i = [], 0
    while i < len(data):
        if data[i:i + 1].isdigit():
            j = i
            while j < len(data) and (data[j:j + 1].isdigit() or data[j:j + 1] in b".eE"):
                j += 1
            start = i - 1 if i > 0 and data[i - 1:i] == b"-" else i
            spans.append((start, j))
            i = j
        else:
            i += 1
    return spans


def hugenum_text(data, rng, kind, turn):
    huge = HUGE[turn % len(HUGE)].encode()  # each number in turn: the smoke cases begin with 1e999
    spans = number_spans(data)
    if kind == "obj" and (not spans or rng.random() < 0.5):  # a new line with the number in it
        template = rng.choice(HUGE_OBJ_LINES)
        line = template.replace("{n}", huge.decode().lstrip("-") if "-{n}" in template else huge.decode())
        lines = data.split(b"\n")
        lines.insert(rng.randrange(len(lines) + 1), line.encode())
        return b"\n".join(lines)
    start, end = rng.choice(spans)
    return data[:start] + huge + data[end:]


def png_chunks(data):
    chunks, at = [], 8
    while at + 12 <= len(data):
        length, = struct.unpack(">I", data[at:at + 4])
        chunks.append((at, length, data[at + 4:at + 8]))
        at += 12 + length
    return chunks


def with_crc(data, at, length):
    """The chunk at `at` given its right CRC again."""
    body = data[at + 4:at + 8 + length]
    return data[:at + 8 + length] + struct.pack(">I", zlib.crc32(body) & 0xffffffff) + data[at + 12 + length:]


def hugenum_png(data, rng):
    at, length, _ = png_chunks(data)[0]  # IHDR: width, height, depth, colour type, ...
    field = rng.choice([(8, ">I"), (12, ">I"), (16, ">B"), (17, ">B")])
    value = rng.choice([0, 1, 0x7fffffff, 0xffffffff, 65536, 1 << 24]) if field[1] == ">I" else rng.choice(
        [0, 3, 7, 15, 17, 255])
    data = bytearray(data)
    data[at + field[0]:at + field[0] + struct.calcsize(field[1])] = struct.pack(field[1], value)
    if rng.random() < 0.5:  # or a chunk length out of all proportion
        chunk = rng.choice(png_chunks(bytes(data)))
        data[chunk[0]:chunk[0] + 4] = struct.pack(">I", rng.choice([0x7fffffff, 0xffffffff, chunk[1] + 1]))
        return bytes(data)
    return with_crc(bytes(data), at, length)


def badcrc_png(data, rng):
    at, length, _ = rng.choice(png_chunks(data))
    data = bytearray(data)
    if length and rng.random() < 0.7:  # the chunk's data changed, its CRC left as it was
        data[at + 8 + rng.randrange(length)] ^= 1 << rng.randrange(8)
    else:
        data[at + 8 + length + rng.randrange(4)] ^= 0xff
    return bytes(data)


def jpeg_segments(data):
    segments, at = [], 2
    while at + 4 <= len(data) and data[at] == 0xff:
        marker, length = data[at + 1], struct.unpack(">H", data[at + 2:at + 4])[0]
        segments.append((at, marker, length))
        if marker == 0xda:  # the scan: entropy-coded data follows
            break
        at += 2 + length
    return segments


def hugenum_jpg(data, rng):
    data = bytearray(data)
    frames = [s for s in jpeg_segments(bytes(data)) if s[1] in (0xc0, 0xc1, 0xc2)]
    if not frames:
        return bitflip(bytes(data), rng)
    at = frames[0][0]
    # SOF: length, precision, height, width, components
    offset, size = rng.choice([(5, 2), (7, 2), (4, 1), (9, 1)])
    value = rng.choice([0, 1, 0xffff]) if size == 2 else rng.choice([0, 3, 16, 255])
    data[at + offset:at + offset + size] = value.to_bytes(size, "big")
    return bytes(data)


def badlength_jpg(data, rng):
    at, _, length = rng.choice(jpeg_segments(data))
    data = bytearray(data)
    data[at + 2:at + 4] = struct.pack(">H", rng.choice([0, 1, 2, length - 1, length + 1, 0xffff]))
    return bytes(data)


def mutate(kind, mutation, data, rng, turn):
    if mutation == "hugenum":
        return hugenum_png(data, rng) if kind == "png" else hugenum_jpg(data, rng) if kind == "jpg" else hugenum_text(
            data, rng, kind, turn)
    return {"bitflip": bitflip, "truncate": truncate, "insert": insert, "badcrc": badcrc_png,
            "badlength": badlength_jpg}[mutation](data, rng)


def environment():
    env = dict(os.environ)
    env.pop("DISPLAY", None)
    return env


def run_case(lablight, seed, number, kind, mutation, work, timeout):
    rng = random.Random("%d-%d" % (seed, number))
    files = base_files(kind)
    target = KINDS[kind][0]
    files[target] = mutate(kind, mutation, files[target], rng, number // len(SCHEDULE))
    folder = work / ("case-%d-%d-%s-%s" % (seed, number, kind, mutation))
    folder.mkdir(parents=True)
    for name, data in files.items():
        (folder / name).write_bytes(data)
    argument = "scene.json" if kind == "scene" else "model.obj"
    command = [str(lablight), argument, "--backend", "egl", "--resolution", "32,32", "--output",
               str(folder / "out" / "render.png"), "--quiet"]
    (folder / "out").mkdir()
    started = time.monotonic()
    try:
        done = subprocess.run(command, cwd=folder, env=environment(), stdout=subprocess.PIPE,
                              stderr=subprocess.PIPE, timeout=timeout)
        code, stderr = done.returncode, done.stderr.decode(errors="replace")
    except subprocess.TimeoutExpired as expired:
        code, stderr = None, (expired.stderr or b"").decode(errors="replace")
    seconds = time.monotonic() - started
    if code is None:
        why = "timeout after %gs" % timeout
    elif code < 0:
        why = "signal %d" % -code
    elif code >= 128:
        why = "exit %d" % code
    elif "ERROR: AddressSanitizer" in stderr or "ERROR: LeakSanitizer" in stderr or "runtime error:" in stderr:
        why = "sanitizer report (exit %d)" % code
    else:
        shutil.rmtree(folder)
        return None, seconds
    (folder / "stderr.txt").write_text(stderr)
    (folder / "repro.sh").write_text("#!/bin/sh\n# %s of %s, case %d of seed %d: %s\ncd \"$(dirname \"$0\")\"\n"
                                     "env -u DISPLAY %s\n" % (mutation, target, number, seed, why,
                                                              " ".join(command[:-3] + ["out/render.png",
                                                                                       "--quiet"])))
    (folder / "repro.sh").chmod(0o755)
    return why, seconds


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("lablight", type=lambda text: Path(text).resolve())
    parser.add_argument("--smoke", action="store_true", help="the fixed cases of ctest (seed 1)")
    parser.add_argument("--seconds", type=float, default=600, help="how long the long mode runs")
    parser.add_argument("--seed", type=int, help="default: 1 with --smoke, else the time")
    parser.add_argument("--out", type=Path, help="where failures are kept (default: a temporary folder)")
    parser.add_argument("--timeout", type=float, default=30, help="seconds per case")
    arguments = parser.parse_args()
    seed = arguments.seed if arguments.seed is not None else 1 if arguments.smoke else int(time.time())
    out = arguments.out or Path(tempfile.mkdtemp(prefix="lablight-mutation-"))
    if not JPEG.exists():
        sys.exit("mutation.py: %s is missing (assimp-testmodels, packages.txt)" % JPEG)
    work = out / "failures"
    shutil.rmtree(work, ignore_errors=True)
    work.mkdir(parents=True)
    print("mutation.py: seed %d, failures kept in %s" % (seed, work), flush=True)
    started = time.monotonic()
    counts, failures, number = {}, [], 0
    while arguments.smoke and number < SMOKE_CASES or not arguments.smoke and (
            time.monotonic() - started < arguments.seconds):
        kind, mutation = SCHEDULE[number % len(SCHEDULE)]
        why, seconds = run_case(arguments.lablight, seed, number, kind, mutation, work, arguments.timeout)
        runs, failed = counts.get((kind, mutation), (0, 0))
        counts[(kind, mutation)] = (runs + 1, failed + (why is not None))
        if why:
            failures.append(number)
            print("FAIL case %d: %s of %s: %s (%.1fs), reproducer %s" % (
                number, mutation, KINDS[kind][0], why, seconds,
                work / ("case-%d-%d-%s-%s" % (seed, number, kind, mutation)) / "repro.sh"), flush=True)
        number += 1
    print("%-6s %-10s %5s %6s" % ("file", "mutation", "cases", "failed"))
    for (kind, mutation), (runs, failed) in counts.items():
        print("%-6s %-10s %5d %6d" % (kind, mutation, runs, failed))
    print("mutation.py: %d cases in %.0fs, %d failed (seed %d)" % (
        number, time.monotonic() - started, len(failures), seed))
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
