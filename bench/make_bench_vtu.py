#!/usr/bin/python3
"""Writes the benchmark's data file: VTK's wavelet on 100x100x100 hexahedra (1,000,000 cells)
as an unstructured grid with its point array RTData, binary, zlib-compressed.

Usage: /usr/bin/python3 bench/make_bench_vtu.py OUT.vtu
"""
import sys

from vtkmodules.vtkFiltersCore import vtkAppendFilter
from vtkmodules.vtkImagingCore import vtkRTAnalyticSource
from vtkmodules.vtkIOXML import vtkXMLUnstructuredGridWriter

source = vtkRTAnalyticSource()
source.SetWholeExtent(0, 100, 0, 100, 0, 100)
grid = vtkAppendFilter()
grid.SetInputConnection(source.GetOutputPort())
grid.Update()
assert grid.GetOutput().GetNumberOfCells() == 1000000
writer = vtkXMLUnstructuredGridWriter()
writer.SetFileName(sys.argv[1])
writer.SetInputData(grid.GetOutput())
writer.SetCompressorTypeToZLib()
writer.Write()
