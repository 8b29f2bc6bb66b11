#!/usr/bin/python3
"""Writes the volumes of LabLight's scientific demo scene into data/volumes.

Run with Debian's Python (python3-vtk9): /usr/bin/python3 data/make_volumes.py. Output is
deterministic, and committed.
"""
import pathlib

from vtkmodules.vtkCommonCore import vtkFloatArray
from vtkmodules.vtkImagingCore import vtkRTAnalyticSource
from vtkmodules.vtkIOXML import vtkXMLImageDataWriter

VOLUMES = pathlib.Path(__file__).resolve().parent / "volumes"


def wavelet():
    """VTK's wavelet (RTData) on 32 cells a side, with 'radius', the distance from its centre."""
    source = vtkRTAnalyticSource()
    source.SetWholeExtent(-16, 16, -16, 16, -16, 16)
    source.Update()
    image = source.GetOutput()
    radius = vtkFloatArray()
    radius.SetName("radius")
    for i in range(image.GetNumberOfPoints()):
        x, y, z = image.GetPoint(i)
        radius.InsertNextValue((x * x + y * y + z * z) ** 0.5)
    image.GetPointData().AddArray(radius)
    return image


def main():
    VOLUMES.mkdir(exist_ok=True)
    writer = vtkXMLImageDataWriter()
    writer.SetFileName(str(VOLUMES / "wavelet.vti"))
    writer.SetInputData(wavelet())
    writer.SetDataModeToAppended()
    writer.SetCompressorTypeToZLib()
    writer.Write()


if __name__ == "__main__":
    main()
