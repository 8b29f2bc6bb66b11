"""LabLight's VTK classes for Python: the lab's lighting, OBJ importer and headless windows.

    import vtk
    import lablight
    lablight.vtkLabShading.Apply(renderer, lablight.vtkLabShading.BlinnPhong)

The EGL window starts whatever was imported first (it initialises GLEW itself). The OSMesa
window needs LabLight's lookup of the GL entry points to be the one VTK's GLEW binds: import
lablight before vtk there, with libOSMesa.so.8 preloaded.
"""
from .LabLightContext import *  # noqa: F401,F403
from .LabLightShading import *  # noqa: F401,F403
from .LabLightImport import *  # noqa: F401,F403
