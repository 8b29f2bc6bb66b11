"""The 1M-cell wavelet of bench/make_bench_vtu.py, read and split across the ranks
(RedistributeDataSet), drawn as Lab Surface coloured by RTData under a point light and the
light kit, saved as a PNG (IceT composites the ranks' pictures). Every rank prints the cells
it holds and, at the end, its peak memory; then the wall time.

Usage: scripts/pvbatch [--np N] examples/paraview/distributed_lab_surface.py IN.vtu OUT.png
(IN.vtu from /usr/bin/python3 bench/make_bench_vtu.py IN.vtu)
"""
import sys
import time

from paraview import simple

start = time.monotonic()
if len(sys.argv) != 3:
    raise SystemExit("usage: distributed_lab_surface.py IN.vtu OUT.png")
vtu_file, png_file = sys.argv[1:]  # names of our own: the programmable filter scripts run in this namespace
# The script runs on the first rank; what a programmable filter or source runs, runs on each.
EACH_RANK = """
from paraview.modules.vtkRemotingCore import vtkProcessModule
controller = vtkProcessModule.GetProcessModule().GetGlobalController()
rank = "rank %d of %d" % (controller.GetLocalProcessId(), controller.GetNumberOfProcesses())
"""
reader = simple.XMLUnstructuredGridReader(FileName=[vtu_file])
redistributed = simple.RedistributeDataSet(Input=reader)
simple.ProgrammableFilter(Input=redistributed, Script=EACH_RANK + """
print("%s: %d cells" % (rank, self.GetInput().GetNumberOfCells()), flush=True)
""").UpdatePipeline()

view = simple.CreateView("RenderView")
view.ViewSize = [960, 720]
view.OrientationAxesVisibility = 0
view.UseColorPaletteForBackground = 0
view.Background = [0.05, 0.05, 0.08]
display = simple.Show(redistributed, view)
display.SetRepresentationType("Lab Surface")
simple.ColorBy(display, ("POINTS", "RTData"))
display.RescaleTransferFunctionToDataRange(False, True)
display.Specular = 0.4
display.SpecularPower = 48
lamp = simple.AddLight(view=view)
lamp.Coords = "Scene"
lamp.Type = "Positional"
lamp.ConeAngle = 90
lamp.Position = [-30, -10, -50]
lamp.AttenuationValues = [1.0, 0.0014, 0.000007]  # Ogre3D's row for range 3250
view.CameraPosition = [-175, -95, -185]  # the wavelet's centre is the corner (0, 0, 0)
view.CameraFocalPoint = [50, 50, 50]
view.CameraViewUp = [0, 1, 0]
simple.SaveScreenshot(png_file, view, ImageResolution=[960, 720])

simple.ProgrammableSource(Script=EACH_RANK + """
import resource
print("%s: peak memory %.0f MiB" % (rank, resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024), flush=True)
""").UpdatePipeline()  # ru_maxrss: kilobytes on Linux
print("wall time %.1f s" % (time.monotonic() - start), flush=True)
