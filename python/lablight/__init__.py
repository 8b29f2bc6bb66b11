"""LabLight's VTK classes for Python: the lab's lighting, OBJ importer and headless windows.

    import vtk
    import lablight
    lablight.vtkLabShading.Apply(renderer, lablight.vtkLabShading.BlinnPhong)

The headless windows start whichever of vtk and lablight was imported first; the OSMesa window
needs libOSMesa.so.8 preloaded (LD_PRELOAD=libOSMesa.so.8).
"""
from .LabLightContext import *  # noqa: F401,F403
from .LabLightShading import *  # noqa: F401,F403
from .LabLightImport import *  # noqa: F401,F403
