"""The wavelet's isosurface as Lab Surface, coloured by its elevation (bottom to top), under two attenuated
point lights (a warm one and a cool one, Ogre3D's rows for ranges 20 and 32) and a dim
directional light; the light kit is off.

Usage: scripts/pvbatch examples/paraview/wavelet_lab_surface.py OUT.png [WIDTH HEIGHT]
"""
import sys

from paraview import simple

if len(sys.argv) not in (2, 4):
    raise SystemExit("usage: wavelet_lab_surface.py OUT.png [WIDTH HEIGHT]")
output = sys.argv[1]
size = [int(sys.argv[2]), int(sys.argv[3])] if len(sys.argv) == 4 else [1280, 720]

wavelet = simple.Wavelet(WholeExtent=[-10, 10, -10, 10, -10, 10])
surface = simple.Contour(Input=wavelet, ContourBy=["POINTS", "RTData"], Isosurfaces=[157.0])
elevation = simple.Elevation(Input=surface, LowPoint=[0, -10, 0], HighPoint=[0, 10, 0])

view = simple.CreateView("RenderView")
view.ViewSize = size
view.OrientationAxesVisibility = 0
view.UseColorPaletteForBackground = 0
view.Background = [0.05, 0.05, 0.08]
view.UseLight = 0  # the light kit off: the lab's lights alone

display = simple.Show(elevation, view)
display.SetRepresentationType("Lab Surface")
simple.ColorBy(display, ("POINTS", "Elevation"))
display.LookupTable.ApplyPreset("Cool to Warm", True)
display.Specular = 0.6
display.SpecularPower = 64
display.LabShadingModel = "Blinn-Phong"


def light(**properties):
    lamp = simple.AddLight(view=view)
    lamp.Coords = "Scene"
    for name, value in properties.items():
        setattr(lamp, name, value)
    return lamp


light(Type="Positional", ConeAngle=90, Position=[14, 6, 12], DiffuseColor=[1.0, 0.92, 0.8],
      AttenuationValues=[1.0, 0.022, 0.0019], Intensity=1.4)   # range 200 row: a wide warm lamp
light(Type="Positional", ConeAngle=90, Position=[-12, -4, 8], DiffuseColor=[0.7, 0.8, 1.0],
      AttenuationValues=[1.0, 0.045, 0.0075], Intensity=1.2)   # range 100: a cool fill nearer by
light(Type="Directional", Position=[0, 10, 10], FocalPoint=[0, 0, 0], DiffuseColor=[1, 1, 1],
      Intensity=0.25, LabAmbient=0.1)                          # from above, dim

view.CameraPosition = [30, 22, 38]
view.CameraFocalPoint = [0, 0, 0]
view.CameraViewUp = [0, 1, 0]
view.CameraViewAngle = 30
simple.SaveScreenshot(output, view, ImageResolution=size)
