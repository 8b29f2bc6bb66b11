#!/usr/bin/env python3
"""The benchmarks' report, from the folder bench/run fills: summary.md (the machine and
its versions, then a table per comparison and per curve) and a PNG plot per curve, drawn
headless by gnuplot. Inputs: Google Benchmark JSON files (NAME.json) and whole-process
rounds (whole-NAME.txt: lines "TOOL WALL_S CPU_USER_S CPU_SYS_S PEAK_KIB").

    report.py RESULTS_DIR
"""
import csv
import datetime
import json
import os
import platform
import shutil
import statistics
import subprocess
import sys
from pathlib import Path

# Curves from Google Benchmark files: name -> (json file, x: a counter's name or "arg",
# series: (benchmark family, the run's field or counter, label), x label, y label).
CURVES = {
    "triangles": ("bench_shading_scale.json", "triangles",
                  [("ShadingAgainstTriangles", "lab_ms", "lab shading"),
                   ("ShadingAgainstTriangles", "vtk_ms", "VTK's own shading")], "triangles", "frame time (ms)"),
    "point lights (the Ogre3D table's range 7)": ("bench_many_lights.json", "lights",
               [("ManyPointLights", "culled_ms", "tile-culled"), ("ManyPointLights", "unculled_ms", "unculled")],
               "point lights over lab8", "frame time (ms)"),
    "point lights (small lamps, Kq 2000)": ("bench_many_lights_lamps.json", "lights",
               [("ManyPointLights", "culled_ms", "tile-culled"), ("ManyPointLights", "unculled_ms", "unculled")],
               "point lights over lab8", "frame time (ms)"),
    "shadowed lights": ("bench_shadows.json", "shadowed",
                        [("ShadowedLights", "shadowed_ms", "shadows"), ("ShadowedLights", "none_ms", "no shadows")],
                        "lights casting shadows over lab8 (of 8 lights)", "still frame time (ms)"),
    "copies": ("bench_scatter.json", "copies",
               [("instanced", "real_time", "instanced (vtkLabInstancedMapper)"),
                ("actors", "real_time", "an actor per copy")], "copies of the crate", "frame time (ms)"),
}
# Curves from CSV files: name -> (csv file, x column, y column, series column, x label, y label).
CSV_CURVES = {
    "import": ("import.csv", "triangles", "median_s", "importer", "triangles (with vt, vn, 4 textured materials)",
               "import time (s)"),
    "copies, whole process": ("scatter.csv", "copies", "seconds", "layout", "copies of the crate",
                              "lablight SCENE --output, wall time (s)"),
}
# Side-by-side tables: name -> (json file, benchmark family, row label from the name's
# arguments, columns).
TABLES = {
    "shading at two resolutions": ("bench_shading_scale.json", "ShadingAtResolution", "x".join,
                                   {"lab_ms": "lab (ms)", "vtk_ms": "VTK (ms)", "lab_over_vtk": "lab / VTK"}),
    "shadows on lab8": ("bench_shadows.json", "ShadowedFrames", lambda args: "lab8, 1280x720",
                        {"none_ms": "no shadows (ms)", "directional_ms": "directional's (ms)",
                         "directional_over_none": "ratio", "point_ms": "a point light's (ms)",
                         "point_over_none": "ratio", "redraw_ms": "maps drawn again (ms)",
                         "orbit_ms": "orbit (ms)", "orbit_shadowed_ms": "orbit, shadows (ms)",
                         "orbit_over_plain": "ratio"}),
}


def runs(folder, file, family):
    """(arguments, counters) of each run of the family, in order."""
    path = folder / file
    if not path.is_file():
        return []
    found = []
    for run in json.loads(path.read_text())["benchmarks"]:
        parts = run["name"].split("/")
        if parts[0] == family:
            found.append(([p for p in parts[1:] if not p.startswith("iterations:")], run))
    return found


def version(package):
    out = subprocess.run(["dpkg-query", "-W", "-f", "${Version}", package], capture_output=True, text=True)
    return out.stdout.strip() or "not installed"


def machine():
    cpu = "unknown CPU"
    for line in Path("/proc/cpuinfo").read_text().splitlines():
        if line.startswith("model name"):
            cpu = line.split(":", 1)[1].strip()
            break
    return (f"{datetime.date.today()}, {cpu}, {os.cpu_count()} cores, Linux {platform.release()}; "
            f"VTK {version('libvtk9.1')}, Mesa {version('libegl-mesa0')}, F3D {version('f3d')}")


def quoted(text):
    """A gnuplot string of the text."""
    return '"' + text.replace("\\", "\\\\").replace('"', '\\"') + '"'


def curve(folder, name, points, labels, xlabel, ylabel):
    """The curve's table, and its plot (NAME.dat and NAME.png) where gnuplot is installed."""
    if not points:
        return []
    slug = "".join(c if c.isalnum() else "-" for c in name)
    data = folder / f"{slug}.dat"
    data.write_text("".join(f"{x} " + " ".join(str(y.get(label, "NaN")) for label in labels) + "\n"
                            for x, y in points))
    rows = [f"\n## {name}\n", f"| {xlabel} | " + " | ".join(labels) + " |", "|---" * (len(labels) + 1) + "|"]
    rows += [f"| {x:.0f} | " + " | ".join(f"{y[label]:.3g}" if label in y else "" for label in labels) + " |"
             for x, y in points]
    if shutil.which("gnuplot"):
        lines = ", ".join(f"{quoted(str(data))} using 1:{i + 2} with linespoints title {quoted(label)} noenhanced"
                          for i, label in enumerate(labels))
        title = quoted(f"{name}: {machine().split(';')[0]}")
        script = (f"set terminal pngcairo size 800,500\nset output {quoted(str(folder / slug) + '.png')}\n"
                  f"set logscale xy\nset grid\nset key left top\nset xlabel {quoted(xlabel)} noenhanced\n"
                  f"set ylabel {quoted(ylabel)} noenhanced\nset title {title} noenhanced\nplot {lines}\n")
        subprocess.run(["gnuplot"], input=script, text=True, check=True, stderr=subprocess.DEVNULL)
        rows.append(f"\n![{name}]({slug}.png)")
    return rows


def whole(folder, path):
    """The medians of a whole-process comparison's rounds, as Markdown rows."""
    rounds = {}
    for line in path.read_text().splitlines():
        tool, wall, user, system, kib = line.split()
        rounds.setdefault(tool, []).append((float(wall), float(user) + float(system), float(kib) / 1024))
    medians = {tool: [statistics.median(r[i] for r in rs) for i in range(3)] for tool, rs in rounds.items()}
    rows = [f"| {tool} | {w:.2f} s | {c:.2f} s | {m:.0f} MiB | {len(rounds[tool])} |" for tool, (w, c, m) in medians.items()]
    *tools, other = list(medians)  # without F3D, lablight alone and no ratio
    b = medians[other]
    for tool in tools:  # each against the last (F3D)
        a = medians[tool]
        rows.append(f"| {tool} / {other} | {a[0] / b[0]:.2f}x | {a[1] / b[1]:.2f}x | {a[2] / b[2]:.2f}x | |")
    return rows


def interaction(path):
    """interaction.csv's rows (scene, mode, median, p95) as Markdown, each scene's reduced
    frames against its full ones."""
    rows = {}
    for row in csv.DictReader(path.open()):
        rows.setdefault(row["scene"], {})[row["mode"]] = (float(row["median_ms"]), float(row["p95_ms"]))
    out = ["\n## interaction: an orbit of the viewer, reduced against full\n",
           "| scene | reduced median | reduced p95 | full median | full p95 | median ratio |", "|---|---|---|---|---|---|"]
    for scene, modes in rows.items():
        (rm, rp), (fm, fp) = modes["reduced"], modes["full"]
        out.append(f"| {scene} | {rm:.1f} ms | {rp:.1f} ms | {fm:.1f} ms | {fp:.1f} ms | {rm / fm:.2f}x |")
    return out


def main():
    folder = Path(sys.argv[1])
    out = [f"# Benchmarks\n\n{machine()}\n"]
    for title, (file, family, label, columns) in TABLES.items():
        found = runs(folder, file, family)
        if found:
            out += [f"\n## {title}\n", "| | " + " | ".join(columns.values()) + " |",
                    "|---" * (len(columns) + 1) + "|"]
            out += [f"| {label(args)} | " + " | ".join(f"{run[c]:.3g}" for c in columns) + " |" for args, run in found]
    for name, (file, x, series, xlabel, ylabel) in CURVES.items():
        points = {}  # x -> {label: y}
        for family, field, label in series:
            for args, run in runs(folder, file, family):
                points.setdefault(run[x] if x != "arg" else float(args[0]), {})[label] = run[field]
        out += curve(folder, name, sorted(points.items()), [label for _, _, label in series], xlabel, ylabel)
    for name, (file, x, y, by, xlabel, ylabel) in CSV_CURVES.items():
        path = folder / file
        if not path.is_file():
            continue
        points = {}
        for row in csv.DictReader(path.open()):
            points.setdefault(float(row[x]), {})[row[by]] = float(row[y])
        labels = sorted({label for values in points.values() for label in values})
        out += curve(folder, name, sorted(points.items()), labels, xlabel, ylabel)
    if (folder / "interaction.csv").is_file():
        out += interaction(folder / "interaction.csv")
    for path in sorted(folder.glob("whole-*.txt")):
        out += [f"\n## whole process: {path.stem[6:]}\n", "| | wall | CPU | peak memory | rounds |", "|---|---|---|---|---|"]
        out += whole(folder, path)
    (folder / "summary.md").write_text("\n".join(out) + "\n")
    print(folder / "summary.md")


if __name__ == "__main__":
    main()
