// VTK's GLEW fetches every OpenGL entry point through glXGetProcAddressARB, which under an
// OSMesa context returns glvnd's stubs: they dispatch to no context and draw nothing.
// Defining the two lookups here interposes libGLX's: while an OSMesa context is current
// they answer with OSMesa's own functions, otherwise they defer to the real ones.
#include <dlfcn.h>

namespace
{
using Proc = void (*)();
using Lookup = Proc (*)(const unsigned char*);

Proc osmesaProc(const unsigned char* name)
{
  using CurrentContext = void* (*)();
  using GetProcAddress = Proc (*)(const char*);
  // Present only when libOSMesa is preloaded, which the OSMesa backend arranges.
  static const auto current = reinterpret_cast<CurrentContext>(dlsym(RTLD_DEFAULT, "OSMesaGetCurrentContext"));
  static const auto lookup = reinterpret_cast<GetProcAddress>(dlsym(RTLD_DEFAULT, "OSMesaGetProcAddress"));
  return current && lookup && current() ? lookup(reinterpret_cast<const char*>(name)) : nullptr;
}

Proc forward(const char* symbol, const unsigned char* name)
{
  if (Proc proc = osmesaProc(name))
  {
    return proc;
  }
  const auto real = reinterpret_cast<Lookup>(dlsym(RTLD_NEXT, symbol));
  return real ? real(name) : nullptr;
}
}

extern "C" Proc glXGetProcAddressARB(const unsigned char* name)
{
  return forward("glXGetProcAddressARB", name);
}

extern "C" Proc glXGetProcAddress(const unsigned char* name)
{
  return forward("glXGetProcAddress", name);
}
