"""The lablight Python module: an OBJ imported and rendered with the lab shading, and the
known quad of test_lab_lighting.cxx checked pixel by pixel against the lighting contract, drawn
by VTK and imported from a glTF file.

Run by ctest with the Python of python3-vtk9, PYTHONPATH at the build tree's (or a staged
install's) lablight package, LABLIGHT_TEST_BACKEND egl or osmesa, LABLIGHT_TEST_IMPORT vtk (the
default) or lablight for the module imported first, and an output folder.
"""
import math
import os
import sys
import unittest

# vtk first, as nearly every VTK script does, or lablight first (LABLIGHT_TEST_IMPORT): the
# headless windows start whichever came first.
if os.environ.get("LABLIGHT_TEST_IMPORT", "vtk") == "vtk":
    import vtk  # noqa: F401
    import lablight
else:
    import lablight
    import vtk  # noqa: F401
from vtkmodules.vtkFiltersSources import vtkPlaneSource
from vtkmodules.vtkIOImage import vtkPNGWriter
from vtkmodules.vtkRenderingCore import vtkActor, vtkPolyDataMapper, vtkRenderer, vtkWindowToImageFilter

SIZE = 200
VIEW_ANGLE = 30.0  # degrees, vertical
EYE_Z = 5.0
# As test_lab_lighting.cxx: 8-bit rounding and GPU float arithmetic stay well under 2/255.
TOLERANCE = 2.0
SOURCE_DIR = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
sys.path.insert(0, os.path.join(SOURCE_DIR, "tests", "support"))
from lab_lighting_reference import shade  # noqa: E402
# A folder of its own for each backend and import order, as ctest runs them side by side.
OUTPUT_DIR = os.path.join(sys.argv.pop(1) if len(sys.argv) > 1 else ".", "python-%s-%s-first" % (
    os.environ.get("LABLIGHT_TEST_BACKEND", "egl"), os.environ.get("LABLIGHT_TEST_IMPORT", "vtk")))
os.makedirs(OUTPUT_DIR, exist_ok=True)


def start_window():
    backend = os.environ.get("LABLIGHT_TEST_BACKEND", "egl")
    window = lablight.vtkLabOSMesaRenderWindow() if backend == "osmesa" else lablight.vtkLabEGLRenderWindow()
    window.SetSize(SIZE, SIZE)
    window.Initialize()
    if window.GetStartError():
        raise RuntimeError(backend + " did not start: " + window.GetStartError())
    return window


def grab(window):
    """The rendered pixels, as a function of (x, y) with row 0 at the top."""
    window.Render()
    pixels = vtkWindowToImageFilter()
    pixels.SetInput(window)
    pixels.SetInputBufferTypeToRGB()
    pixels.ReadFrontBufferOff()
    pixels.Update()
    image = pixels.GetOutput()
    scalars = image.GetPointData().GetScalars()
    width, height, _ = image.GetDimensions()
    return image, lambda x, y: scalars.GetTuple3((height - 1 - y) * width + x)


def directional(direction, colour=(1, 1, 1), ambient=0.2, specular=0.5):
    light = lablight.vtkLabLight()
    light.SetColor(*colour)
    light.SetAmbientStrength(ambient)
    light.SetSpecularStrength(specular)
    light.SetLightTypeToSceneLight()
    light.SetPositional(False)
    light.SetPosition(*(-c for c in direction))  # vtkLight travels from Position to FocalPoint
    light.SetFocalPoint(0, 0, 0)
    return light


def point(position, attenuation, colour=(1, 1, 1), ambient=0.2, specular=0.5):
    light = directional((0, 0, -1), colour, ambient, specular)
    light.SetPositional(True)
    light.SetConeAngle(180)  # >= 90: shines in all directions
    light.SetPosition(*position)
    light.SetAttenuationValues(*attenuation)
    return light


def expect_quad_matches(test, pixel, kd, ks, ns, eye_lights, phong):
    """The quad's interior pixels (seen from (0, 0, 5)) against the contract, within 2/255."""
    t = math.tan(math.radians(VIEW_ANGLE) / 2)
    sampled, wrong, worst, first_wrong = 0, 0, 0.0, ""
    for y in range(2, SIZE, 6):
        for x in range(2, SIZE, 6):
            ray = [(2 * (x + 0.5) / SIZE - 1) * t, (1 - 2 * (y + 0.5) / SIZE) * t, -1.0]
            p = [EYE_Z * c for c in ray]  # where the ray meets z_eye = -5
            if abs(p[0]) > 0.95 or abs(p[1]) > 0.95:
                continue
            expected = [255 * c for c in shade(p, [0, 0, 1], kd, ks, ns, eye_lights, phong)]
            got = pixel(x, y)
            error = max(abs(g - e) for g, e in zip(got, expected))
            worst = max(worst, error)
            sampled += 1
            if error > TOLERANCE:
                wrong += 1
                first_wrong = first_wrong or "pixel (%d, %d): got %s, expected %s" % (x, y, got, expected)
    test.assertGreaterEqual(sampled, 200, "too few interior pixels sampled")
    test.assertEqual(wrong, 0, "%d of %d pixels differ by more than %g/255 (worst %g); first %s"
                     % (wrong, sampled, TOLERANCE, worst, first_wrong))


def look_from_the_front(renderer):
    camera = renderer.GetActiveCamera()
    camera.SetPosition(0, 0, EYE_Z)
    camera.SetFocalPoint(0, 0, 0)
    camera.SetViewUp(0, 1, 0)
    camera.SetViewAngle(VIEW_ANGLE)
    camera.SetClippingRange(0.5, 20.0)


class KnownQuad(unittest.TestCase):
    """The quad z = 0, x and y in [-1, 1], seen from (0, 0, 5): eye space is world - (0, 0, 5)."""

    def render(self, kd, ns, lights, model):
        plane = vtkPlaneSource()
        plane.SetOrigin(-1, -1, 0)
        plane.SetPoint1(1, -1, 0)
        plane.SetPoint2(-1, 1, 0)
        mapper = vtkPolyDataMapper()
        mapper.SetInputConnection(plane.GetOutputPort())
        actor = vtkActor()
        actor.SetMapper(mapper)
        prop = actor.GetProperty()
        prop.SetDiffuseColor(*kd)
        prop.SetDiffuse(1.0)
        prop.SetSpecularColor(1, 1, 1)
        prop.SetSpecular(1.0)
        if ns > 128:  # vtkProperty's SpecularPower stops at 128
            lablight.vtkLabShading.SetShininess(prop, ns)
            self.assertEqual(prop.GetSpecularPower(), 128)
            self.assertEqual(lablight.vtkLabShading.GetShininess(prop), ns)
        else:
            prop.SetSpecularPower(ns)
        renderer = vtkRenderer()
        renderer.SetBackground(0, 0, 0)
        renderer.AddActor(actor)
        for light in lights:
            renderer.AddLight(light)
        look_from_the_front(renderer)
        # The one-call way: the plain mapper becomes a vtkLabPolyDataMapper.
        self.assertEqual(lablight.vtkLabShading.Apply(renderer, model), 0)
        self.assertIsInstance(actor.GetMapper(), lablight.vtkLabPolyDataMapper)
        window = start_window()
        window.AddRenderer(renderer)
        return grab(window)[1]

    def expect_matches_contract(self, kd, ns, lights, model=lablight.vtkLabShading.BlinnPhong):
        pixel = self.render(kd, ns, [light for light, _ in lights], model)
        expect_quad_matches(self, pixel, kd, (1, 1, 1), ns, [spec for _, spec in lights],
                            model == lablight.vtkLabShading.Phong)

    @staticmethod
    def lit_directional(direction, colour=(1, 1, 1), ambient=0.2, specular=0.5):
        return directional(direction, colour, ambient, specular), \
            (direction, None, (1, 0, 0), colour, ambient, specular)

    @staticmethod
    def lit_point(position, attenuation, colour=(1, 1, 1), ambient=0.2, specular=0.5):
        eye = (position[0], position[1], position[2] - EYE_Z)
        return point(position, attenuation, colour, ambient, specular), \
            (None, eye, attenuation, colour, ambient, specular)

    def test_directional_light(self):
        self.expect_matches_contract((1.0, 0.5, 0.2), 32, [self.lit_directional((-0.3, -0.4, -1.0))])

    def test_shininess_above_128(self):
        self.expect_matches_contract((0.3, 0.3, 0.3), 400, [self.lit_directional((0.1, 0.05, -1.0))])

    def test_point_light_with_the_labs_own_coefficients(self):
        self.expect_matches_contract((1, 1, 1), 32, [self.lit_point((-0.5, 0.5, 1.0), (1.0, 0.0045, 0.0075))])

    def directional_and_two_point_lights(self):
        return [self.lit_directional((0.0, -1.0, -0.5), (0.3, 0.3, 0.35), 0.1, 0.3),
                self.lit_point((-1.0, 0.0, 1.5), (1.0, 0.35, 0.44), (1.0, 0.3, 0.2)),  # Ogre range 13
                self.lit_point((1.0, 0.5, 1.5), (1.0, 0.22, 0.20), (0.2, 0.5, 1.0), 0.05, 1.0)]  # 20

    def test_directional_and_two_point_lights(self):
        self.expect_matches_contract((0.8, 0.8, 0.8), 64, self.directional_and_two_point_lights())

    def test_directional_and_two_point_lights_phong(self):
        self.expect_matches_contract((0.8, 0.8, 0.8), 64, self.directional_and_two_point_lights(),
                                     lablight.vtkLabShading.Phong)


class Shadows(unittest.TestCase):
    """A small square at z = 1 over the known quad, lit along (1, 0, -1): its shadow falls on
    the quad at x in [0.7, 1.3], where with the light's shadows on only its ambient term is left."""

    def render(self, shadows):
        renderer = vtkRenderer()
        for origin, p1, p2 in (((-1, -1, 0), (1, -1, 0), (-1, 1, 0)), ((-0.3, -0.3, 1), (0.3, -0.3, 1), (-0.3, 0.3, 1))):
            plane = vtkPlaneSource()
            plane.SetOrigin(*origin)
            plane.SetPoint1(*p1)
            plane.SetPoint2(*p2)
            mapper = vtkPolyDataMapper()
            mapper.SetInputConnection(plane.GetOutputPort())
            actor = vtkActor()
            actor.SetMapper(mapper)
            actor.GetProperty().SetDiffuseColor(0.8, 0.8, 0.8)
            actor.GetProperty().SetSpecular(0.0)
            renderer.AddActor(actor)
        light = directional((1, 0, -1))
        light.SetShadows(shadows)
        renderer.AddLight(light)
        camera = renderer.GetActiveCamera()
        camera.SetPosition(0, 0, EYE_Z)
        camera.SetFocalPoint(0, 0, 0)
        camera.SetViewAngle(VIEW_ANGLE)
        camera.SetClippingRange(0.5, 20.0)
        self.assertEqual(lablight.vtkLabShading.Apply(renderer), 0)
        window = start_window()
        window.AddRenderer(renderer)
        return grab(window)[1]

    def test_a_light_with_shadows_on_leaves_its_ambient_term_in_the_shadow(self):
        t = math.tan(math.radians(VIEW_ANGLE) / 2)
        x = int((0.85 / (EYE_Z * t) + 1) / 2 * SIZE)  # the quad at (0.85, 0, 0)
        lit = 255 * 0.8 * (0.2 + math.sqrt(0.5))
        hidden = 255 * 0.8 * 0.2
        for shadows, expected in ((False, lit), (True, hidden)):
            got = self.render(shadows)(x, SIZE // 2)
            self.assertLessEqual(max(abs(g - expected) for g in got), 3, "shadows %s: got %s, expected %g"
                                 % (shadows, got, expected))


class ImportedObj(unittest.TestCase):
    def test_crate_renders_with_the_lab_shading(self):
        renderer = vtkRenderer()
        window = start_window()
        window.AddRenderer(renderer)
        importer = lablight.vtkLabOBJImporter()
        importer.SetFileName(os.path.join(SOURCE_DIR, "data/models/crate.obj"))
        importer.SetRenderWindow(window)
        importer.Update()
        self.assertEqual(importer.GetErrorMessage(), "")
        self.assertGreater(renderer.GetActors().GetNumberOfItems(), 0)
        renderer.AddLight(directional((-0.4, -0.6, -1.0)))
        renderer.AddLight(point((1.5, 1.5, 2.0), (1.0, 0.22, 0.20), (1.0, 0.8, 0.6)))
        self.assertEqual(lablight.vtkLabShading.Apply(renderer), 0)
        renderer.ResetCamera()
        renderer.GetActiveCamera().Azimuth(30)
        renderer.GetActiveCamera().Elevation(20)
        image, pixel = grab(window)
        writer = vtkPNGWriter()
        writer.SetFileName(os.path.join(OUTPUT_DIR, "test_python_crate.png"))
        writer.SetInputData(image)
        writer.Write()
        lit = sum(1 for y in range(0, SIZE, 4) for x in range(0, SIZE, 4) if max(pixel(x, y)) > 20)
        self.assertGreater(lit, 200, "the crate covers too few pixels")


# The known quad as a glTF file: base colour 0.2, 0.1, 0.05; metallic 0 and roughness 1 are the
# lab's Ks 0.04 and Ns 1 (the glTF texture coordinates and normals as glTF writes them).
QUAD_GLTF = """{"asset": {"version": "2.0"}, "scene": 0, "scenes": [{"nodes": [0]}], "nodes": [{"mesh": 0}],
 "materials": [{"pbrMetallicRoughness": {"baseColorFactor": [0.2, 0.1, 0.05, 1], "metallicFactor": 0,
   "roughnessFactor": 1}}],
 "meshes": [{"primitives": [{"attributes": {"POSITION": 0, "NORMAL": 1}, "indices": 2, "material": 0}]}],
 "buffers": [{"byteLength": 108, "uri": "data:application/octet-stream;base64,\
AACAvwAAgL8AAAAAAACAPwAAgL8AAAAAAACAPwAAgD8AAAAAAACAvwAAgD8AAAAAAAAAAAAAAAAAAIA/AAAAAAAAAAAAAIA/\
AAAAAAAAAAAAAIA/AAAAAAAAAAAAAIA/AAABAAIAAAACAAMA"}],
 "bufferViews": [{"buffer": 0, "byteOffset": 0, "byteLength": 48}, {"buffer": 0, "byteOffset": 48, "byteLength": 48},
   {"buffer": 0, "byteOffset": 96, "byteLength": 12}],
 "accessors": [{"bufferView": 0, "componentType": 5126, "count": 4, "type": "VEC3", "min": [-1, -1, 0], "max": [1, 1, 0]},
   {"bufferView": 1, "componentType": 5126, "count": 4, "type": "VEC3"},
   {"bufferView": 2, "componentType": 5123, "count": 6, "type": "SCALAR"}]}"""


class ImportedGltf(unittest.TestCase):
    def imported(self, name, gltf):
        """The glTF text written to `name` and imported into a new renderer of a new window."""
        path = os.path.join(OUTPUT_DIR, name)
        with open(path, "w") as f:
            f.write(gltf)
        renderer = vtkRenderer()
        window = start_window()
        window.AddRenderer(renderer)
        importer = lablight.vtkLabSceneImporter()
        importer.SetFileName(path)
        importer.SetRenderWindow(window)
        importer.Update()
        self.assertEqual(importer.GetErrorMessage(), "")
        self.assertEqual(renderer.GetActors().GetNumberOfItems(), 1)
        return renderer, window

    def test_a_gltf_quad_matches_the_contract(self):
        renderer, window = self.imported("test_python_quad.gltf", QUAD_GLTF)
        light = (-0.3, -0.4, -1.0)
        renderer.AddLight(directional(light, (0.8, 0.8, 0.8)))
        look_from_the_front(renderer)
        self.assertEqual(lablight.vtkLabShading.Apply(renderer), 0)
        pixel = grab(window)[1]
        expect_quad_matches(self, pixel, (0.2, 0.1, 0.05), (0.04, 0.04, 0.04), 1,
                            [(light, None, (1, 0, 0), (0.8, 0.8, 0.8), 0.2, 0.5)], False)

    def test_the_files_point_light_is_the_labs(self):
        """A KHR_lights_punctual point light: a vtkLabLight as lablight makes it (colour times
        intensity, VTK's attenuation for its range, the lab's strengths), lighting the quad."""
        gltf = QUAD_GLTF.replace('"scenes": [{"nodes": [0]}], "nodes": [{"mesh": 0}],', """"scenes": [{"nodes": [0, 1]}],
 "nodes": [{"mesh": 0}, {"translation": [0.4, 0.3, 1.2], "extensions": {"KHR_lights_punctual": {"light": 0}}}],
 "extensionsUsed": ["KHR_lights_punctual"], "extensions": {"KHR_lights_punctual": {"lights": [{"type": "point",
   "color": [1, 0.9, 0.8], "intensity": 3, "range": 30}]}},""")
        self.assertNotEqual(gltf, QUAD_GLTF)
        renderer, window = self.imported("test_python_point_light.gltf", gltf)
        self.assertEqual(renderer.GetLights().GetNumberOfItems(), 1)
        light = renderer.GetLights().GetItemAsObject(0)
        self.assertTrue(light.IsA("vtkLabLight"), light.GetClassName())
        self.assertEqual((light.GetAmbientStrength(), light.GetSpecularStrength()), (0.2, 0.5))
        look_from_the_front(renderer)
        self.assertEqual(lablight.vtkLabShading.Apply(renderer), 0)
        image, pixel = grab(window)
        writer = vtkPNGWriter()
        writer.SetFileName(os.path.join(OUTPUT_DIR, "test_python_point_light.png"))
        writer.SetInputData(image)
        writer.Write()
        expect_quad_matches(self, pixel, (0.2, 0.1, 0.05), (0.04, 0.04, 0.04), 1,
                            [(None, (0.4, 0.3, 1.2 - EYE_Z), (1, 0, 1 / (30 * 30 * 0.01)), (3, 2.7, 2.4), 0.2, 0.5)],
                            False)

    def test_a_missing_file_is_one_line(self):
        importer = lablight.vtkLabSceneImporter()
        importer.SetFileName(os.path.join(OUTPUT_DIR, "no-such.glb"))
        importer.Update()
        self.assertTrue(importer.GetErrorMessage().endswith("no-such.glb: cannot be imported: no such file"),
                        importer.GetErrorMessage())


if __name__ == "__main__":
    unittest.main()
