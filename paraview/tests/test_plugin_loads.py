"""The LabLight plugin loads in pvbatch (from PV_PLUGIN_PATH): Lab Surface is a representation
type of polygonal, unstructured and image data, with the lab's defaults, and ParaView's lights
have the lab's terms with theirs."""

from paraview import simple

failures = []


def expect(what, got, wanted):
    if got != wanted:
        failures.append("%s: got %r, expected %r" % (what, got, wanted))


view = simple.CreateView("RenderView")
wavelet = simple.Wavelet()
for source in (simple.Sphere(), simple.AppendDatasets(Input=wavelet), wavelet):  # polygonal, unstructured, image
    display = simple.Show(source, view)
    types = display.GetProperty("Representation").Available
    expect("Lab Surface among %s's representation types" % source.GetXMLName(), "Lab Surface" in types, True)
if failures:
    raise AssertionError("test_plugin_loads: the plugin is not loaded: " + "; ".join(failures))
display.SetRepresentationType("Lab Surface")
expect("Representation", display.Representation, "Lab Surface")
expect("LabShadingModel", display.LabShadingModel, "Blinn-Phong")
expect("LabColorSpace", display.LabColorSpace, "Linear")
expect("LabShadingModel's choices", display.GetProperty("LabShadingModel").Available, ["Blinn-Phong", "Phong"])
expect("LabColorSpace's choices", display.GetProperty("LabColorSpace").Available, ["Linear", "sRGB"])
light = simple.AddLight(view=view)
expect("AttenuationValues", list(light.AttenuationValues), [1.0, 0.0, 0.0])
expect("LabAmbient", light.LabAmbient, 0.2)
expect("LabSpecular", light.LabSpecular, 0.5)
simple.Render(view)

# An exception, not sys.exit: pvbatch then still closes its views before the X connection.
if failures:
    raise AssertionError("test_plugin_loads: " + "; ".join(failures))
