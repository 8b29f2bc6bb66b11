#!/usr/bin/env python3
"""lablight --batch over a manifest with passing, failing, erring (a bad model), timing-out,
resized and new cases: the statuses and exit codes, report.json, the JUnit file's required
elements (Ant's JUnit.xsd), the HTML page parsed (every image it names exists, failures
first), --update-baselines, bad manifests (one line, exit 1), and batch workers rendering
exactly what a process per case does.

    test_batch.py LABLIGHT SOURCE_DIR OUT_DIR
"""
import html.parser
import json
import os
import shutil
import subprocess
import sys
import unittest
import xml.etree.ElementTree as ElementTree
from pathlib import Path

LABLIGHT, SOURCE, OUT = sys.argv[1], Path(sys.argv[2]).resolve(), Path(sys.argv[3]).resolve()
FLAT = str(SOURCE / "data/scenes/lab-flat.json")
SMALL = ["--resolution", "160,90"]


def lablight(*arguments):
    env = {k: v for k, v in os.environ.items() if k != "DISPLAY"}
    return subprocess.run([LABLIGHT, "--backend", "egl", *arguments], env=env, capture_output=True, text=True,
                          timeout=600)


class Page(html.parser.HTMLParser):
    """The images and the sections (id, class) of the report page, in order."""

    def __init__(self):
        super().__init__()
        self.images, self.sections = [], []

    def handle_starttag(self, tag, attributes):
        attributes = dict(attributes)
        if tag == "img":
            self.images.append(attributes["src"])
        if tag == "section":
            self.sections.append((attributes["id"], attributes["class"]))


class Batch(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.folder = OUT / "batch"
        shutil.rmtree(cls.folder, ignore_errors=True)
        cls.folder.mkdir(parents=True)
        made = lablight(FLAT, *SMALL, "--output", str(cls.folder / "flat.png"))
        assert made.returncode == 0, made.stderr
        small = lablight(FLAT, "--resolution", "100,100", "--output", str(cls.folder / "square.png"))
        assert small.returncode == 0, small.stderr
        (cls.folder / "bad.obj").write_bytes(b"not an OBJ\0\0\0")
        # 100000 crates at 1280x720: many seconds of work, killed after half a second.
        (cls.folder / "slow.json").write_text(json.dumps({"version": 1, "objects": [{"scatter": {
            "model": str(SOURCE / "data/models/crate.obj"), "count": 100000,
            "min": [-50, 0, -50], "max": [50, 5, 50]}}]}))
        cls.manifest = cls.folder / "cases.json"
        cls.manifest.write_text(json.dumps({"version": 1, "cases": [
            {"name": "matches", "scene": FLAT, "options": SMALL, "baseline": "flat.png"},
            {"name": "red", "scene": FLAT, "options": SMALL + ["--background", "0.6,0.2,0.2"],
             "baseline": "flat.png", "metric": "ssim"},
            {"name": "bad-model", "model": "bad.obj", "options": SMALL, "baseline": "flat.png"},
            {"name": "slow", "scene": "slow.json", "options": ["--resolution", "1280,720"], "baseline": "flat.png",
             "timeout": 0.5},
            {"name": "resized", "scene": FLAT, "options": SMALL, "baseline": "square.png", "metric": "pixels"},
            {"name": "loose", "scene": FLAT, "options": SMALL + ["--background", "0.6,0.2,0.2"],
             "baseline": "flat.png", "metric": "pixels", "threshold": 1},
        ]}))
        cls.report = cls.folder / "report"
        cls.batch = lablight("--batch", str(cls.manifest), "--report", str(cls.report), "-j", "2")
        cls.cases = {c["name"]: c for c in json.loads((cls.report / "report.json").read_text())["cases"]}

    def test_statuses_and_exit_code(self):
        self.assertEqual(self.batch.returncode, 4, self.batch.stderr)
        self.assertEqual({n: c["status"] for n, c in self.cases.items()},
                         {"matches": "pass", "red": "fail", "bad-model": "error", "slow": "timeout",
                          "resized": "fail", "loose": "pass"})
        self.assertEqual(self.cases["matches"]["score"], 0)
        self.assertEqual(self.cases["matches"]["threshold"], 0.001)
        self.assertGreater(self.cases["red"]["score"], self.cases["red"]["threshold"])
        self.assertEqual(self.cases["red"]["threshold"], 0.12)
        self.assertEqual(self.cases["loose"]["threshold"], 1)
        self.assertIn("bad.obj: line 1: binary data", self.cases["bad-model"]["error"])
        self.assertEqual(self.cases["slow"]["error"], "killed after its timeout of 0.5 s")
        self.assertLess(self.cases["slow"]["time"], 10)
        self.assertIn("the render is 160x90, the baseline 100x100", self.cases["resized"]["error"])
        self.assertTrue(all(c["backend"] == "egl" for c in self.cases.values()))
        self.assertIn("2 of 6 cases passed", self.batch.stdout)

    def test_difference_images_beside_each_mismatch(self):
        red = self.cases["red"]
        for image in ("baseline", "render", "difference"):
            self.assertTrue((self.report / red[image]).is_file(), image)
        self.assertEqual(self.cases["matches"]["difference"], "")

    def test_junit_has_the_required_elements(self):
        root = ElementTree.parse(self.report / "junit.xml").getroot()
        self.assertEqual(root.tag, "testsuites")
        suite = root.find("testsuite")
        for attribute in ("name", "tests", "failures", "errors", "time", "timestamp", "hostname", "id", "package"):
            self.assertIn(attribute, suite.attrib)
        for element in ("properties", "system-out", "system-err"):
            self.assertIsNotNone(suite.find(element), element)
        self.assertEqual((suite.get("tests"), suite.get("failures"), suite.get("errors")), ("6", "2", "2"))
        outcome = {}
        for case in suite.findall("testcase"):
            for attribute in ("name", "classname", "time"):
                self.assertIn(attribute, case.attrib)
            problems = [child for child in case if child.tag in ("failure", "error")]
            for problem in problems:
                self.assertIn("message", problem.attrib)
                self.assertIn("type", problem.attrib)
            outcome[case.get("name")] = problems[0].tag if problems else "passed"
        self.assertEqual(outcome, {"matches": "passed", "red": "failure", "bad-model": "error", "slow": "error",
                                   "resized": "failure", "loose": "passed"})

    def test_html_names_only_existing_images_and_shows_failures_first(self):
        page = Page()
        page.feed((self.report / "index.html").read_text())
        self.assertGreaterEqual(len(page.images), 5)
        for image in page.images:
            self.assertTrue((self.report / image).is_file(), image)
        self.assertEqual(sorted(n for n, _ in page.sections), sorted(self.cases))
        kinds = [kind for _, kind in page.sections]
        self.assertEqual(kinds, sorted(kinds), "failed sections come before passed ones")
        self.assertEqual(kinds.count("failed"), 4)

    def test_update_baselines_writes_them_only_when_asked(self):
        manifest = self.folder / "new.json"
        manifest.write_text(json.dumps({"cases": [{"name": "new", "scene": FLAT, "options": SMALL,
                                                   "baseline": "fresh/new.png"}]}))
        missing = lablight("--batch", str(manifest), "--report", str(self.folder / "new-report"))
        self.assertEqual(missing.returncode, 4)
        self.assertIn("fresh/new.png: no baseline", missing.stdout)
        self.assertFalse((self.folder / "fresh").exists(), "never written without --update-baselines")
        updated = lablight("--batch", str(manifest), "--report", str(self.folder / "new-report"),
                           "--update-baselines")
        self.assertEqual(updated.returncode, 0, updated.stdout)
        self.assertTrue((self.folder / "fresh/new.png").is_file(), "its folder made too")
        again = lablight("--batch", str(manifest), "--report", str(self.folder / "new-report"))
        self.assertEqual(again.returncode, 0, again.stdout)

    def test_workers_render_what_a_process_per_case_renders(self):
        # Cases that leave the most behind (shadow-map passes, maps, sRGB, data files), each
        # followed by a plain one; other sizes, multisampling, and a second backend.
        scenes = SOURCE / "data/scenes"
        cases = []
        for scene in ("lab-spot-shadows", "lab-diffuse-maps", "lab-srgb", "wavelet", "lab-flat"):
            cases += [{"name": scene, "scene": str(scenes / f"{scene}.json"), "options": SMALL},
                      {"name": f"flat-after-{scene}", "scene": FLAT, "options": SMALL}]
        cases += [{"name": "larger", "scene": FLAT, "options": ["--resolution", "200,120"]},
                  {"name": "msaa", "scene": FLAT, "options": SMALL + ["--anti-aliasing", "msaa"]},
                  {"name": "osmesa", "scene": FLAT, "options": SMALL, "backend": "osmesa"},
                  {"name": "egl-again", "scene": FLAT, "options": ["--resolution", "120,200"]}]
        for case in cases:
            case["baseline"] = f"{case['name']}.png"
        renders = {}
        for mode in ("--process-per-case", "-j1"):
            folder = self.folder / f"workers{mode}"
            shutil.rmtree(folder, ignore_errors=True)
            folder.mkdir()
            (folder / "cases.json").write_text(json.dumps({"version": 1, "cases": cases}))
            run = lablight("--batch", str(folder / "cases.json"), "--report", str(folder / "report"),
                           "--update-baselines", mode)
            self.assertEqual(run.returncode, 0, run.stdout)
            renders[mode] = {case["name"]: (folder / case["baseline"]).read_bytes() for case in cases}
        for case in cases:
            same = renders["-j1"][case["name"]] == renders["--process-per-case"][case["name"]]
            self.assertTrue(same, f"{case['name']}: the worker's render differs")

    def test_bad_manifests_are_one_line_and_exit_one(self):
        bad = self.folder / "bad.json"
        for text, line in [
            ('{"cases": [{"name": "a", "sceen": "x.json", "baseline": "a.png"}]}', "cases[0].sceen: unknown key"),
            ('{"cases": [{"name": "a", "scene": "x.json", "baseline": "a.png"}]}', "cases[0].scene: no such file 'x.json'"),
            ('{"cases": [{"name": "a/b", "model": "bad.obj", "baseline": "a.png"}]}',
             "cases[0].name: 'a/b' is no folder name (letters, digits, '.', '-' and '_')"),
            ('{"cases": [{"name": "a", "model": "bad.obj", "baseline": "a.png"}, '
             '{"name": "a", "model": "bad.obj", "baseline": "b.png"}]}', "cases[1].name: 'a' names another case too"),
            ('{"cases": [{"name": "a", "model": "bad.obj", "baseline": "a.png", "timeout": -1}]}',
             "cases[0].timeout: -1 is out of range [0.001, 86400]"),
            ('{"cases": [{"name": "a", "model": "bad.obj", "baseline": "a.png", "metric": "psnr"}]}',
             "cases[0].metric: unknown value 'psnr' (expected vtk, ssim, pixels)"),
            ('{"cases": []}', "cases: no cases"),
            ('{"cases": [}', "line 1, column 12: syntax error while parsing value - unexpected '}'; expected '[', '{', or a literal"),
        ]:
            bad.write_text(text)
            run = lablight("--batch", str(bad), "--report", str(self.folder / "never"))
            self.assertEqual(run.returncode, 1, text)
            self.assertEqual(run.stderr, f"lablight: {bad}: {line}\n")
        self.assertFalse((self.folder / "never" / "report.json").exists())
        (self.folder / "a-file").write_text("not a folder")
        blocked = lablight("--batch", str(self.manifest), "--report", str(self.folder / "a-file"))
        self.assertEqual((blocked.returncode, blocked.stderr),
                         (1, f"lablight: {self.folder / 'a-file'}: cannot be made a folder\n"))
        usage = lablight("--batch", str(bad))
        self.assertEqual((usage.returncode, usage.stderr), (2, "lablight: --batch: give --report DIR too\n"))


if __name__ == "__main__":
    unittest.main(argv=sys.argv[:1], verbosity=2)
