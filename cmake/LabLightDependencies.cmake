# Every dependency is a Debian bookworm package (packages.txt).

# Debian's VTK config makes VTK::mpi link MPI::MPI_C, which only FindMPI defines, so
# find_package(VTK) fails at generate time without it. LabLight uses no MPI: an empty
# imported target satisfies the reference without pulling an MPI dev package in.
if(NOT TARGET MPI::MPI_C)
  add_library(MPI::MPI_C INTERFACE IMPORTED)
endif()

set(LABLIGHT_VTK_COMPONENTS
  CommonCore CommonDataModel CommonExecutionModel CommonTransforms
  FiltersCore FiltersSources FiltersGeneral FiltersGeometry # the outer surface of non-polygonal data
  IOImage IOImport IOGeometry IOXML IOLegacy IOPLY # the data files lablight reads (LabDataFiles.cxx)
  ImagingCore ImagingColor ImagingGeneral ImagingMath # the ssim metric: luminance, Gaussian window, products
  InteractionStyle
  RenderingCore RenderingOpenGL2 RenderingUI RenderingFreeType RenderingAnnotation)
# The Python wrapping (python/) builds for the Python that has Debian's vtkmodules, not one
# found first on PATH. It is found here because VTK's own targets refer to Python3::Module.
set(Python3_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "The Python of python3-vtk9")
find_package(Python3 3.11 REQUIRED COMPONENTS Interpreter Development.Module)
find_package(VTK 9.1 REQUIRED COMPONENTS ${LABLIGHT_VTK_COMPONENTS})

find_package(OpenGL REQUIRED COMPONENTS EGL)
find_package(X11 REQUIRED)
# OSMesa is never linked (its gl* would shadow glvnd's for the X and EGL backends);
# only its header is needed, and the library is preloaded at run time.
find_path(OSMESA_INCLUDE_DIR GL/osmesa.h REQUIRED)

find_package(glm REQUIRED)
find_package(tinyobjloader REQUIRED)
# Polygons of more than 4096 corners are triangulated by CGAL's constrained Delaunay
# triangulation (header-only here; it brings GMP).
# CGAL's package declares BUILD_TESTING off when it is found first: ours is on by default.
option(BUILD_TESTING "Build the testing tree." ON)
find_package(CGAL 5 REQUIRED)
# Textures and baselines are decoded with libpng and libjpeg-turbo directly (VTK's readers
# let libpng's longjmp kill the process on a corrupt file): the same libraries VTK links.
find_package(PNG REQUIRED)
find_package(JPEG REQUIRED)
# stb_image decodes the other formats maps come in (BMP, TGA, PNM, HDR, GIF, PSD).
find_package(PkgConfig REQUIRED)
pkg_check_modules(stb REQUIRED IMPORTED_TARGET stb)
find_package(nlohmann_json 3 REQUIRED)
find_package(CLI11 REQUIRED)
# GoogleTest is found in tests/, Google Benchmark in bench/: only when they are built.
