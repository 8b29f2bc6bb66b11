"""check_png.py FILE WIDTH HEIGHT: the PNG has that size and is not one flat colour."""
import sys

from vtkmodules.vtkIOImage import vtkPNGReader

path, width, height = sys.argv[1], int(sys.argv[2]), int(sys.argv[3])
reader = vtkPNGReader()
if not reader.CanReadFile(path):
    sys.exit(path + ": not a readable PNG")
reader.SetFileName(path)
reader.Update()
image = reader.GetOutput()
size = image.GetDimensions()[:2]
if size != (width, height):
    sys.exit("%s: %dx%d, expected %dx%d" % (path, size[0], size[1], width, height))
scalars = image.GetPointData().GetScalars()
background = scalars.GetTuple3(0)
# A lit surface covers a good part of the frame: a blank or black render has no such pixels.
covered = sum(1 for i in range(0, width * height, 7) if scalars.GetTuple3(i) != background)
if covered * 7 < width * height // 10:
    sys.exit("%s: only %d of %d sampled pixels differ from the corner's colour"
             % (path, covered, width * height // 7))
print("%s: %dx%d, %d of %d sampled pixels drawn" % (path, width, height, covered, width * height // 7))
