#!/usr/bin/env python3
"""The scores of the three --reference metrics on the project's scenes, for the README's
table and the metrics' default thresholds: each scene of data/scenes rendered at 640x360 on
EGL, then again with its camera moved by one pixel sideways, its lights 2% dimmer, and its
maps off (--no-maps: the scenes' maps all missing), each compared with the first render.

    bench/metric_scales.py build/bin/lablight [OUT_DIR]
"""
import json
import math
import os
import re
import subprocess
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
WIDTH, HEIGHT = 640, 360
METRICS = ["vtk", "ssim", "pixels"]


def lablight(program, arguments):
    env = {k: v for k, v in os.environ.items() if k != "DISPLAY"}
    common = ["--backend", "egl", "--resolution", f"{WIDTH},{HEIGHT}"]
    return subprocess.run([program] + common + arguments, env=env, capture_output=True, text=True)


def shifted(scene, folder):
    """The scene with its camera and focal point moved one pixel's width to the right."""
    camera = scene["camera"]
    position, focal = camera["position"], camera["focal_point"]
    up = camera.get("view_up", [0, 1, 0])
    look = [f - p for f, p in zip(focal, position)]
    distance = math.sqrt(sum(c * c for c in look))
    right = [look[1] * up[2] - look[2] * up[1], look[2] * up[0] - look[0] * up[2], look[0] * up[1] - look[1] * up[0]]
    length = math.sqrt(sum(c * c for c in right))
    pixel = 2 * distance * math.tan(math.radians(camera["view_angle"]) / 2) / HEIGHT
    step = [c / length * pixel for c in right]
    camera["position"] = [p + s for p, s in zip(position, step)]
    camera["focal_point"] = [f + s for f, s in zip(focal, step)]
    return scene


def dimmer(scene, folder):
    """The scene with every light's colour 2% lower (a light left without one is white)."""
    for light in scene["lights"]:
        light["color"] = [0.98 * c for c in light.get("color", [1, 1, 1])]
    return scene


def absolute_models(scene, folder):
    for item in scene["objects"]:
        target = item.get("scatter", item)
        target["model"] = str((folder / target["model"]).resolve())
    return scene


def score(program, scene_file, baseline, metric, extra):
    run = lablight(program, [str(scene_file), "--reference", str(baseline), "--reference-metric", metric,
                             "--reference-threshold", "1"] + extra)
    found = re.search(r"reference error (\S+)", run.stdout)
    if not found:
        sys.exit(f"{scene_file}: {run.stderr.strip()}")
    return float(found.group(1))


def main():
    program = sys.argv[1]
    out = Path(sys.argv[2] if len(sys.argv) > 2 else "build/metric-scales")
    out.mkdir(parents=True, exist_ok=True)
    rows = []
    for scene_file in sorted((ROOT / "data/scenes").glob("*.json")):
        name = scene_file.stem
        baseline = out / f"{name}.png"
        run = lablight(program, [str(scene_file), "--output", str(baseline)])
        if run.returncode != 0:
            sys.exit(run.stderr)
        scores = {}
        for change, edit in [("1 px camera shift", shifted), ("lights 2% dimmer", dimmer)]:
            scene = edit(absolute_models(json.loads(scene_file.read_text()), scene_file.parent), scene_file.parent)
            changed = out / f"{name}.{edit.__name__}.json"
            changed.write_text(json.dumps(scene))
            scores[change] = [score(program, changed, baseline, m, []) for m in METRICS]
        scores["maps missing"] = [score(program, scene_file, baseline, m, ["--no-maps"]) for m in METRICS]
        scores["same scene again"] = [score(program, scene_file, baseline, m, []) for m in METRICS]
        rows.append((name, scores))
    changes = ["1 px camera shift", "lights 2% dimmer", "maps missing", "same scene again"]
    print("| scene | " + " | ".join(changes) + " |")
    print("|---|" + "---|" * len(changes))
    for name, scores in rows:
        print(f"| {name} | " + " | ".join(" / ".join(f"{v:.2g}" for v in scores[c]) for c in changes) + " |")
    print("\n(each cell: vtk / ssim / pixels with tolerance 16)")

if __name__ == "__main__":
    main()
