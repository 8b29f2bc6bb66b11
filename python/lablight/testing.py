"""Image regression tests from Python (pytest, unittest): lablight's own comparison.

    import lablight.testing
    png = lablight.testing.render("scene.json", "out/scene.png", "--resolution", "640,360")
    result = lablight.testing.compare(png, "baselines/scene.png", metric="ssim")
    assert result.matches, result.message

compare takes a PNG or a VTK render window (its pixels are written beside the baseline as
BASELINE.render.png) and runs `lablight --compare`, so the metrics, their defaults and the
heat map written on a mismatch (RENDER.diff.png) are the program's (README, Regression
testing). The program is the one installed beside this package, or LABLIGHT_EXECUTABLE.
"""
import os
import re
import subprocess
from dataclasses import dataclass
from pathlib import Path
from typing import Optional

__all__ = ["Comparison", "LablightError", "compare", "executable", "render"]


class LablightError(RuntimeError):
    """lablight could not render or compare: a bad scene, model or baseline (its one line)."""


@dataclass
class Comparison:
    matches: bool
    score: Optional[float]       # the metric's score; None when the images could not be compared
    threshold: Optional[float]
    difference: Optional[str]    # the heat map's path, written on a mismatch
    message: str                 # lablight's line: why it does not match, or empty


def executable():
    """The lablight program: LABLIGHT_EXECUTABLE, else PREFIX/bin/lablight beside this package."""
    given = os.environ.get("LABLIGHT_EXECUTABLE")
    if given:
        return given
    # PREFIX/lib/python3/dist-packages/lablight/testing.py (the same shape in the build tree)
    return str(Path(__file__).resolve().parents[4] / "bin" / "lablight")


def _run(arguments):
    environment = dict(os.environ)
    environment.pop("LD_PRELOAD", None)  # lablight preloads what it needs (OSMesa) itself
    return subprocess.run([executable(), *arguments], capture_output=True, text=True, env=environment)


def _last_line(text):
    lines = [line for line in text.splitlines() if line]
    return lines[-1].removeprefix("lablight: ") if lines else ""


def render(scene, png, *options, backend="egl"):
    """Renders a scene file (or an OBJ model) headless to png; returns png's path."""
    run = _run([str(scene), "--backend", backend, *map(str, options), "--output", str(png), "--quiet"])
    if run.returncode != 0:
        raise LablightError(_last_line(run.stderr) or f"lablight exited with {run.returncode}")
    return str(png)


def _window_png(window, baseline):
    from vtkmodules.vtkIOImage import vtkPNGWriter
    from vtkmodules.vtkRenderingCore import vtkWindowToImageFilter

    pixels = vtkWindowToImageFilter()
    pixels.SetInput(window)
    pixels.SetInputBufferTypeToRGB()
    pixels.ReadFrontBufferOff()
    pixels.Update()
    png = str(Path(baseline).with_suffix(".render.png"))
    writer = vtkPNGWriter()
    writer.SetFileName(png)
    writer.SetInputConnection(pixels.GetOutputPort())
    writer.Write()
    return png


def compare(window_or_png, baseline, metric="vtk", threshold=None, tolerance=None):
    """Compares a PNG, or what a render window shows, with the baseline PNG.

    metric is vtk, ssim or pixels; threshold (the largest score that still matches) and
    tolerance (the pixels metric's) default to the metric's. A missing baseline is written
    from the image and does not match. Raises LablightError for a baseline or image that
    cannot be read.
    """
    png = str(window_or_png) if isinstance(window_or_png, (str, os.PathLike)) else _window_png(window_or_png, baseline)
    arguments = ["--compare", png, "--reference", str(baseline), "--reference-metric", metric]
    if threshold is not None:
        arguments += ["--reference-threshold", repr(float(threshold))]
    if tolerance is not None:
        arguments += ["--reference-tolerance", str(int(tolerance))]
    run = _run(arguments)
    if run.returncode not in (0, 4):
        raise LablightError(_last_line(run.stderr) or f"lablight exited with {run.returncode}")
    found = re.search(r"reference error (\S+) \(threshold (\S+)\)", run.stdout)
    difference = str(Path(png).with_suffix(".diff.png"))
    return Comparison(matches=run.returncode == 0,
                      score=float(found.group(1)) if found else None,
                      threshold=float(found.group(2)) if found else None,
                      difference=difference if run.returncode == 4 and os.path.exists(difference) else None,
                      message=_last_line(run.stderr) if run.returncode == 4 else "")
