# A VTK program that uses an installed LabLight: configure it with
#   cmake -S examples/embed -B build-embed -DCMAKE_PREFIX_PATH=<LabLight's prefix>
cmake_minimum_required(VERSION 3.16)
project(LabLightEmbed LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)

find_package(LabLight 0.1 REQUIRED)
find_package(VTK REQUIRED COMPONENTS FiltersCore ImagingCore IOImage)

add_executable(lablight_embed embed.cxx)
target_compile_options(lablight_embed PRIVATE -Wall -Wextra)
target_link_libraries(lablight_embed PRIVATE LabLight::LabLight ${VTK_LIBRARIES})
vtk_module_autoinit(TARGETS lablight_embed MODULES LabLight::Shading LabLight::Context ${VTK_LIBRARIES})
