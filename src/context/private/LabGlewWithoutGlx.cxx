// Debian's GLEW 2.2 is built for GLX: glewInit() ends in glxewInit(), which fails unless a
// GLX display is current, so VTK cannot start on an EGL or OSMesa context ("GLEW could
// not be initialized"). glxewInit is bound by the dynamic linker, so defining it here
// interposes GLEW's own: GLX contexts still get the real one, others skip it.
#include "LabGlewWithoutGlx.h"

#include <dlfcn.h>

extern "C" unsigned int glxewInit()
{
  using Function = unsigned int (*)();
  using CurrentContext = void* (*)();
  static const auto real = reinterpret_cast<Function>(dlsym(RTLD_NEXT, "glxewInit"));
  static const auto glxCurrent = reinterpret_cast<CurrentContext>(dlsym(RTLD_DEFAULT, "glXGetCurrentContext"));
  const unsigned int glewOk = 0;
  return real && glxCurrent && glxCurrent() ? real() : glewOk;
}

bool lablight::glewWithoutGlxActive(std::string& why)
{
  if (dlsym(RTLD_DEFAULT, "glxewInit") == reinterpret_cast<void*>(&glxewInit))
  {
    return true;
  }
  why = "GLEW's glxewInit is bound before LabLight's (link LabLight before GLEW, and load "
        "it with RTLD_GLOBAL)";
  return false;
}
