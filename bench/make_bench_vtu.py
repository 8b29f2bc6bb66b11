#!/usr/bin/python3
"""Writes the benchmark's data file: VTK's wavelet on SIDE^3 hexahedra (default 100: 1,000,000
cells) as an unstructured grid with its point array RTData, binary, zlib-compressed.

Usage: /usr/bin/python3 bench/make_bench_vtu.py OUT.vtu [SIDE]
"""
import sys

from vtkmodules.vtkFiltersCore import vtkAppendFilter
from vtkmodules.vtkImagingCore import vtkRTAnalyticSource
from vtkmodules.vtkIOXML import vtkXMLUnstructuredGridWriter

source = vtkRTAnalyticSource()
side = int(sys.argv[2]) if len(sys.argv) > 2 else 100
source.SetWholeExtent(0, side, 0, side, 0, side)
grid = vtkAppendFilter()
grid.SetInputConnection(source.GetOutputPort())
grid.Update()
assert grid.GetOutput().GetNumberOfCells() == side ** 3
writer = vtkXMLUnstructuredGridWriter()
writer.SetFileName(sys.argv[1])
writer.SetInputData(grid.GetOutput())
writer.SetCompressorTypeToZLib()
writer.Write()
