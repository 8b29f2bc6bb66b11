"""LabLight's VTK classes for Python: the lab's lighting, OBJ importer and headless windows.

    import lablight  # before vtk: see below
    lablight.vtkLabShading.Apply(renderer, lablight.vtkLabShading.BlinnPhong)

The headless windows need liblablight-context's glxewInit to be the one VTK's GLEW binds, which
holds when lablight is imported before VTK's OpenGL module is first loaded (or when
liblablight-context.so is in LD_PRELOAD). GLEW binds its symbols once, when it is loaded,
so the context module is imported first.
"""
import os
import sys
import warnings

if ("vtkmodules.vtkRenderingOpenGL2" in sys.modules
        and "liblablight-context" not in os.environ.get("LD_PRELOAD", "")):
    warnings.warn(
        "lablight was imported after vtkmodules.vtkRenderingOpenGL2 (import vtk loads it): "
        "vtkLabEGLRenderWindow and vtkLabOSMesaRenderWindow cannot start; import lablight "
        "first, or put liblablight-context.so in LD_PRELOAD", RuntimeWarning, stacklevel=2)

from .LabLightContext import *  # noqa: E402,F401,F403
from .LabLightShading import *  # noqa: E402,F401,F403
from .LabLightImport import *  # noqa: E402,F401,F403
