#include "LabOSMesa.h"

#include <dlfcn.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>

namespace
{
constexpr const char* restartedMarker = "LABLIGHT_OSMESA_RESTARTED";
}

bool lablight::osmesaPreloaded()
{
  // glGetString must resolve into libOSMesa itself, not into glvnd's libOpenGL.
  void* glGetString = dlsym(RTLD_DEFAULT, "glGetString");
  void* osmesa = dlopen(osmesaLibrary, RTLD_LAZY | RTLD_NOLOAD);
  if (!glGetString || !osmesa)
  {
    return false;
  }
  const bool first = dlsym(osmesa, "glGetString") == glGetString;
  dlclose(osmesa);
  return first;
}

std::string lablight::restartWithOSMesa(char** argv)
{
  if (std::getenv(restartedMarker))
  {
    return std::string("preloading ") + osmesaLibrary + " did not put its OpenGL first";
  }
  void* probe = dlopen(osmesaLibrary, RTLD_LAZY | RTLD_LOCAL);
  if (!probe)
  {
    return std::string(osmesaLibrary) + " is not installed (" + dlerror() + ")";
  }
  dlclose(probe);
  std::string preload = osmesaLibrary;
  if (const char* existing = std::getenv("LD_PRELOAD"); existing && *existing)
  {
    preload += std::string(":") + existing;
  }
  setenv("LD_PRELOAD", preload.c_str(), 1);
  setenv(restartedMarker, "1", 1);
  execv("/proc/self/exe", argv);
  return std::string("restarting with ") + osmesaLibrary + " preloaded failed: " + std::strerror(errno);
}
