"""Renders a wavelet split across the ranks (RedistributeDataSet) as Lab Surface under a point
light, the light kit on, to OUT.png: test_ranks_agree compares the pictures of 1 and 2 ranks.
Usage: pvbatch ranks_render.py OUT.png"""
import sys

from paraview import simple

simple._DisableFirstRenderCameraReset()
grid = simple.AppendDatasets(Input=simple.Wavelet(WholeExtent=[0, 30, 0, 30, 0, 30]))
pieces = simple.RedistributeDataSet(Input=grid)
view = simple.CreateView("RenderView")
view.ViewSize = [300, 300]
view.OrientationAxesVisibility = 0
display = simple.Show(pieces, view)
display.SetRepresentationType("Lab Surface")
simple.ColorBy(display, ("POINTS", "RTData"))
display.RescaleTransferFunctionToDataRange(False, True)
display.Specular = 0.5
lamp = simple.AddLight(view=view)
lamp.Coords = "Scene"
lamp.Type = "Positional"
lamp.ConeAngle = 90
lamp.Position = [-10, -5, -15]
lamp.AttenuationValues = [1.0, 0.022, 0.0019]
view.CameraPosition = [-55, -30, -60]
view.CameraFocalPoint = [15, 15, 15]
view.CameraViewUp = [0, 1, 0]
simple.SaveScreenshot(sys.argv[1], view, ImageResolution=[300, 300])
