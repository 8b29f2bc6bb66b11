#!/usr/bin/env python3
"""Checks the import curve's CSV files (import_curve.sh --smoke): a row per file and importer,
each grid's 2 * side^2 triangles from both, times and peaks that are numbers above 0, and
every run's actors textured (four materials, each with a map_Kd).
usage: check_import_csv.py import.csv import-runs.csv SIDE..."""
import csv
import sys


def main():
    summary, runs, sides = sys.argv[1], sys.argv[2], [int(side) for side in sys.argv[3:]]
    rows = list(csv.DictReader(open(summary)))
    importers = ["vtkLabOBJImporter", "vtkOBJImporter"]
    expected = [(2 * side * side, importer) for side in sides for importer in importers]
    got = [(int(row["triangles"]), row["importer"]) for row in rows]
    assert got == expected, f"{summary}: rows {got}, expected {expected}"
    for row in rows:
        for key in ["bytes", "median_s", "min_s", "max_s", "median_cpu_s", "median_peak_mib", "baseline_mib"]:
            assert float(row[key]) > 0, f"{summary}: {row['file']} {row['importer']}: {key} is {row[key]}"
        assert float(row["min_s"]) <= float(row["median_s"]) <= float(row["max_s"]), f"{summary}: {row}"
    for row in csv.DictReader(open(runs)):
        # vtkOBJImporter adds an actor before the first usemtl too (textured, empty).
        assert int(row["textured_actors"]) >= 4, f"{runs}: {row['file']} {row['importer']}: not textured"
    print(f"{summary}: {len(rows)} rows, as expected")


if __name__ == "__main__":
    main()
