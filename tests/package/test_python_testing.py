"""lablight.testing: render a scene file, compare PNGs and a render window with baselines,
the metrics' scores and defaults, the heat map on a mismatch, and the errors raised.

Run by ctest with the Python of python3-vtk9 and PYTHONPATH at the build tree's (or a
staged install's) lablight package, DISPLAY unset, and an output folder.
"""
import os
import shutil
import sys
import unittest
from pathlib import Path

import lablight
import lablight.testing
from vtkmodules.vtkFiltersSources import vtkSphereSource
from vtkmodules.vtkRenderingCore import vtkActor, vtkPolyDataMapper, vtkRenderer

SOURCE_DIR = Path(__file__).resolve().parents[2]
OUT = Path(sys.argv.pop(1) if len(sys.argv) > 1 else ".").resolve() / "python-testing"
FLAT = SOURCE_DIR / "data/scenes/lab-flat.json"


class Testing(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        shutil.rmtree(OUT, ignore_errors=True)
        OUT.mkdir(parents=True)
        cls.baseline = lablight.testing.render(FLAT, OUT / "flat.png", "--resolution", "160,90")
        cls.white = lablight.testing.render(FLAT, OUT / "white.png", "--resolution", "160,90",
                                            "--background", "1,1,1")

    def test_a_render_matches_itself_with_each_metric_and_its_default_threshold(self):
        for metric, threshold in (("vtk", 0.001), ("ssim", 0.12), ("pixels", 0.15)):
            result = lablight.testing.compare(self.baseline, self.baseline, metric=metric)
            self.assertEqual((result.matches, result.score, result.threshold), (True, 0.0, threshold), metric)
            self.assertIsNone(result.difference)

    def test_a_mismatch_has_its_score_message_and_heat_map(self):
        result = lablight.testing.compare(self.white, self.baseline, metric="ssim")
        self.assertFalse(result.matches)
        self.assertGreater(result.score, 0.12)
        self.assertIn("the render differs", result.message)
        self.assertEqual(result.difference, str(OUT / "white.diff.png"))
        self.assertTrue(os.path.isfile(result.difference))
        loose = lablight.testing.compare(self.white, self.baseline, metric="ssim", threshold=1.5)
        self.assertTrue(loose.matches)
        self.assertEqual(loose.threshold, 1.5)
        # No channel of any pixel is off by more than 255.
        self.assertEqual(lablight.testing.compare(self.white, self.baseline, metric="pixels", tolerance=255).score, 0)

    def test_a_render_window_is_compared_and_a_missing_baseline_written(self):
        window = lablight.vtkLabEGLRenderWindow()
        window.SetSize(120, 80)
        window.Initialize()
        self.assertEqual(window.GetStartError(), "")
        renderer = vtkRenderer()
        window.AddRenderer(renderer)
        sphere = vtkSphereSource()
        mapper = vtkPolyDataMapper()
        mapper.SetInputConnection(sphere.GetOutputPort())
        actor = vtkActor()
        actor.SetMapper(mapper)
        renderer.AddActor(actor)
        window.Render()
        baseline = OUT / "sphere.png"
        first = lablight.testing.compare(window, baseline)
        self.assertFalse(first.matches)
        self.assertIn("no baseline", first.message)
        self.assertTrue(baseline.is_file())
        again = lablight.testing.compare(window, baseline)
        self.assertEqual((again.matches, again.score), (True, 0.0))
        actor.GetProperty().SetColor(1, 0, 0)
        window.Render()
        red = lablight.testing.compare(window, baseline, metric="pixels")
        self.assertFalse(red.matches)
        self.assertTrue(os.path.isfile(OUT / "sphere.render.diff.png"))

    def test_bad_input_raises_with_lablights_line(self):
        with self.assertRaises(lablight.testing.LablightError) as missing:
            lablight.testing.render(OUT / "none.json", OUT / "none.png")
        self.assertEqual(str(missing.exception), f"{OUT / 'none.json'}: no such file")
        text = OUT / "text.png"
        text.write_text("no PNG")
        with self.assertRaises(lablight.testing.LablightError) as unreadable:
            lablight.testing.compare(self.baseline, text)
        self.assertEqual(str(unreadable.exception), f"{text}: not a PNG that can be read")


if __name__ == "__main__":
    unittest.main(verbosity=2)
