"""Fails unless two PNGs of one size agree within 3/255 on 99% of their pixels (the tolerance
of test_lab_surface). Usage: pvbatch compare_images.py A.png B.png"""
import sys

from paraview.vtk.util.numpy_support import vtk_to_numpy
from vtkmodules.vtkIOImage import vtkPNGReader


def pixels(path):
    reader = vtkPNGReader()
    reader.SetFileName(path)
    reader.Update()
    image = reader.GetOutput()
    if image.GetNumberOfPoints() == 0:
        raise AssertionError("compare_images: %s: no image" % path)
    return image.GetDimensions(), vtk_to_numpy(image.GetPointData().GetScalars()).astype(int)


(size_a, a), (size_b, b) = pixels(sys.argv[1]), pixels(sys.argv[2])
if size_a != size_b:
    raise AssertionError("compare_images: %s is %s, %s is %s" % (sys.argv[1], size_a, sys.argv[2], size_b))
agree = (abs(a - b).max(axis=1) <= 3).mean()
print("compare_images: %.4f of the pixels agree within 3/255" % agree)
if agree < 0.99:
    raise AssertionError("compare_images: %s and %s: only %.4f of the pixels agree" % (sys.argv[1], sys.argv[2], agree))
