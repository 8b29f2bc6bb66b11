"""The known quad of the main suite's test_lab_lighting.cxx in ParaView: z = 0, x and y in
[-1, 1], seen from (0, 0, 5) at a 30-degree view angle, so that eye space is world - (0, 0, 5),
drawn as Lab Surface in a view of its own with the light kit off (its headlight with it)."""
import math
import os
import sys

from paraview import simple
from paraview.vtk.util.numpy_support import vtk_to_numpy
from vtkmodules.vtkIOImage import vtkPNGReader

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "tests", "support"))
from lab_lighting_reference import shade, srgb_decode, srgb_encode  # noqa: E402

SIZE = 200
VIEW_ANGLE = 30.0  # degrees, vertical
EYE_Z = 5.0

simple._DisableFirstRenderCameraReset()  # the camera is the test's, not fitted to the quad


def quad_view():
    """A view of the quad as Lab Surface, no light in it yet; returns (view, display)."""
    plane = simple.Plane(Origin=[-1, -1, 0], Point1=[1, -1, 0], Point2=[-1, 1, 0])
    view = simple.CreateView("RenderView")
    view.ViewSize = [SIZE, SIZE]
    view.OrientationAxesVisibility = 0
    view.UseColorPaletteForBackground = 0
    view.Background = [0, 0, 0]
    view.UseLight = 0  # the light kit, and the headlight that is part of it
    display = simple.Show(plane, view)
    display.SetRepresentationType("Lab Surface")
    view.CameraPosition = [0, 0, EYE_Z]
    view.CameraFocalPoint = [0, 0, 0]
    view.CameraViewUp = [0, 1, 0]
    view.CameraViewAngle = VIEW_ANGLE
    return view, display


def point_light(view, position, attenuation, colour=(1, 1, 1), ambient=None, specular=None):
    """A scene point light (positional, cone 90: all directions); ambient and specular
    strengths left out keep the plugin's defaults."""
    light = simple.AddLight(view=view)
    light.Coords = "Scene"
    light.Type = "Positional"
    light.ConeAngle = 90
    light.Position = list(position)
    light.DiffuseColor = list(colour)
    light.AttenuationValues = list(attenuation)
    if ambient is not None:
        light.LabAmbient = ambient
    if specular is not None:
        light.LabSpecular = specular
    return light


def grab(view, path):
    """Renders the view into a PNG at `path`; returns its pixels, rows from the top, as
    numbers 0 to 255 (an array of SIZE x SIZE x 3)."""
    simple.SaveScreenshot(path, view, ImageResolution=[SIZE, SIZE])
    reader = vtkPNGReader()
    reader.SetFileName(path)
    reader.Update()
    image = reader.GetOutput()
    width, height, _ = image.GetDimensions()
    pixels = vtk_to_numpy(image.GetPointData().GetScalars()).reshape(height, width, -1)[:, :, :3]
    return pixels[::-1].astype(float)


def interior_points():
    """Each pixel whose ray meets the quad well inside its edges: (x, y, eye-space point)."""
    t = math.tan(math.radians(VIEW_ANGLE) / 2)
    for y in range(SIZE):
        for x in range(SIZE):
            ray = [(2 * (x + 0.5) / SIZE - 1) * t, (1 - 2 * (y + 0.5) / SIZE) * t, -1.0]
            p = [EYE_Z * c for c in ray]  # where the ray meets z_eye = -5
            if abs(p[0]) < 0.95 and abs(p[1]) < 0.95:
                yield x, y, p


def expected_colour(p, kd, ks, ns, lights, phong, srgb):
    """The contract's colour at eye-space p on the quad (normal +z), 0 to 255; lights as
    lab_lighting_reference.shade takes them, their colours and Kd, Ks as written."""
    if srgb:
        decode = lambda c: [srgb_decode(x) for x in c]  # noqa: E731
        kd, ks = decode(kd), decode(ks)
        lights = [(l, q, k, decode(c), a, s) for l, q, k, c, a, s in lights]
    colour = shade(p, [0, 0, 1], kd, ks, ns, lights, phong)
    return [255 * (srgb_encode(c) if srgb else c) for c in colour]


def eye_point_light(position, attenuation, colour=(1, 1, 1), ambient=0.2, specular=0.5):
    """The world-space point light above, in lab_lighting_reference.shade's terms."""
    return (None, (position[0], position[1], position[2] - EYE_Z), attenuation, colour, ambient, specular)
