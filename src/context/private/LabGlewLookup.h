// GLEW's lookup of OpenGL entry points, pointed at OSMesa's while an OSMesa context is current.
#ifndef LabGlewLookup_h
#define LabGlewLookup_h

#include <string>

namespace lablight
{
/// Debian's GLEW is built for GLX: glewInit() fetches every entry point through
/// glXGetProcAddressARB, which under an OSMesa context hands out glvnd's stubs (they draw
/// nothing, and the extensions read through them come out empty). The dynamic linker bound
/// GLEW's import of it when GLEW was loaded, to libGLX's or to another, depending on what was
/// loaded first (Python's `import vtk` binds it at once), so no symbol of ours can win. This
/// rewrites that import in GLEW's own relocation slots: while an OSMesa context is current the
/// lookup answers with OSMesaGetProcAddress, otherwise with the one bound before. Once per
/// process; returns false, with the reason, where GLEW's import cannot be found.
bool routeGlewLookupsToOSMesa(std::string& why);
}

#endif
