// Lets VTK's GLEW initialise on contexts that are not GLX (see LabGlewWithoutGlx.cxx).
#ifndef LabGlewWithoutGlx_h
#define LabGlewWithoutGlx_h

#include <string>

namespace lablight
{
/// True when this library's glxewInit is the one the dynamic linker binds; else says why.
bool glewWithoutGlxActive(std::string& why);
}

#endif
