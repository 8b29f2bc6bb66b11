#!/usr/bin/env python3
"""A batch report's index.html as a user sees it, in headless Chromium (tests/support's
ChromiumPage): every image loaded (natural size above 0), failures first in the table and the
sections, and nothing asked of the network: every request is a file of the report.

    test_report_browser.py LABLIGHT SOURCE_DIR OUT_DIR [SCREENSHOT]
"""
import json
import os
import shutil
import subprocess
import sys
import unittest
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "support"))
from chromium_page import ChromiumPage  # noqa: E402

LABLIGHT, SOURCE, OUT = sys.argv[1], Path(sys.argv[2]).resolve(), Path(sys.argv[3]).resolve()
SCREENSHOT = Path(sys.argv[4]) if len(sys.argv) > 4 else OUT / "report-browser" / "screenshot.png"
FLAT = str(SOURCE / "data/scenes/lab-flat.json")
SMALL = ["--resolution", "160,90"]
FAILED = ("crash", "timeout", "error", "fail")


def lablight(*arguments):
    env = {k: v for k, v in os.environ.items() if k != "DISPLAY"}
    return subprocess.run([LABLIGHT, "--backend", "egl", *arguments], env=env, capture_output=True, text=True,
                          timeout=600)


class ReportInBrowser(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        folder = OUT / "report-browser"
        shutil.rmtree(folder, ignore_errors=True)
        folder.mkdir(parents=True)
        made = lablight(FLAT, *SMALL, "--output", str(folder / "flat.png"))
        assert made.returncode == 0, made.stderr
        (folder / "bad.obj").write_bytes(b"not an OBJ\0\0\0")
        # Passing cases first in the manifest: the page must put the failures before them.
        (folder / "cases.json").write_text(json.dumps({"version": 1, "cases": [
            {"name": "matches", "scene": FLAT, "options": SMALL, "baseline": "flat.png"},
            {"name": "also-matches", "scene": FLAT, "options": SMALL, "baseline": "flat.png", "metric": "pixels"},
            {"name": "red", "scene": FLAT, "options": SMALL + ["--background", "0.6,0.2,0.2"],
             "baseline": "flat.png"},
            {"name": "bad-model", "model": "bad.obj", "options": SMALL, "baseline": "flat.png"},
        ]}))
        batch = lablight("--batch", str(folder / "cases.json"), "--report", str(folder / "report"), "-j", "2")
        assert batch.returncode == 4, batch.stderr
        cls.report = folder / "report"
        cases = json.loads((cls.report / "report.json").read_text())["cases"]
        cls.images = sorted(c[k] for c in cases for k in ("baseline", "render", "difference") if c[k])
        cls.page = ChromiumPage((cls.report / "index.html").as_uri())
        SCREENSHOT.parent.mkdir(parents=True, exist_ok=True)
        cls.page.screenshot(SCREENSHOT)

    @classmethod
    def tearDownClass(cls):
        cls.page.close()

    def test_every_image_loaded(self):
        images = self.page.evaluate(
            "[...document.images].map(i => [i.getAttribute('src'), i.complete, i.naturalWidth, i.naturalHeight])")
        self.assertEqual(sorted(src for src, *_ in images), self.images)  # those report.json names
        self.assertEqual(len(images), 8)  # the failure's baseline, render and difference; the error's baseline
        for src, complete, width, height in images:
            self.assertTrue(complete and width > 0 and height > 0, f"{src}: {width}x{height}, complete {complete}")

    def test_failures_first(self):
        rows = self.page.evaluate("[...document.querySelectorAll('table tr td.status')].map(c => c.textContent)")
        sections = self.page.evaluate("[...document.querySelectorAll('section')].map(s => [s.id, s.className])")
        self.assertEqual([s for s, _ in sections], ["bad-model", "red", "matches", "also-matches"])
        self.assertEqual(rows, ["error", "fail", "pass", "pass"])
        self.assertEqual([c for _, c in sections], ["failed", "failed", "passed", "passed"])
        self.assertTrue(all(r.lower() in FAILED for r in rows[:2]))

    def test_no_network(self):
        asked, failed = self.page.requests()
        page = (self.report / "index.html").as_uri()
        self.assertEqual(sorted(asked), sorted([page] + [(self.report / i).as_uri() for i in self.images]))
        self.assertEqual(failed, [])


if __name__ == "__main__":
    unittest.main(argv=sys.argv[:1])
