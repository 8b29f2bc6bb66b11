#include "vtkLabOSMesaRenderWindow.h"

#include "LabGlewLookup.h"
#include "LabOSMesa.h"

#include <vtkObjectFactory.h>

#include <GL/osmesa.h>

#include <dlfcn.h>

vtkStandardNewMacro(vtkLabOSMesaRenderWindow);

void vtkLabOSMesaRenderWindow::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Context: " << this->Context << "\n";
  os << indent << "BufferSize: " << this->BufferSize[0] << " " << this->BufferSize[1] << "\n";
}

namespace
{
// OSMesa is not linked (see the header), so its functions are looked up once.
struct OSMesaFunctions
{
  decltype(&OSMesaCreateContextAttribs) createContext = nullptr;
  decltype(&OSMesaDestroyContext) destroyContext = nullptr;
  decltype(&OSMesaMakeCurrent) makeCurrent = nullptr;
  decltype(&OSMesaGetCurrentContext) currentContext = nullptr;

  OSMesaFunctions()
  {
    createContext = reinterpret_cast<decltype(createContext)>(dlsym(RTLD_DEFAULT, "OSMesaCreateContextAttribs"));
    destroyContext = reinterpret_cast<decltype(destroyContext)>(dlsym(RTLD_DEFAULT, "OSMesaDestroyContext"));
    makeCurrent = reinterpret_cast<decltype(makeCurrent)>(dlsym(RTLD_DEFAULT, "OSMesaMakeCurrent"));
    currentContext = reinterpret_cast<decltype(currentContext)>(dlsym(RTLD_DEFAULT, "OSMesaGetCurrentContext"));
  }
  bool complete() const { return createContext && destroyContext && makeCurrent && currentContext; }
};

const OSMesaFunctions& osmesa()
{
  static const OSMesaFunctions functions;
  return functions;
}
}

vtkLabOSMesaRenderWindow::~vtkLabOSMesaRenderWindow()
{
  this->Shutdown();
}

bool vtkLabOSMesaRenderWindow::CreateContext(std::string& why)
{
  if (!lablight::osmesaPreloaded() || !osmesa().complete())
  {
    why = std::string(lablight::osmesaLibrary) +
      " is not preloaded (start the program with LD_PRELOAD=" + lablight::osmesaLibrary + ")";
    return false;
  }
  if (!lablight::routeGlewLookupsToOSMesa(why))
  {
    return false;
  }
  const int attributes[] = { OSMESA_FORMAT, OSMESA_RGBA, OSMESA_DEPTH_BITS, 24, OSMESA_STENCIL_BITS, 8, OSMESA_PROFILE,
    OSMESA_CORE_PROFILE, OSMESA_CONTEXT_MAJOR_VERSION, 3, OSMESA_CONTEXT_MINOR_VERSION, 2, 0 };
  this->Context = osmesa().createContext(attributes, nullptr);
  if (!this->Context)
  {
    why = "OSMesaCreateContextAttribs(OpenGL 3.2 core) failed";
    return false;
  }
  this->ResizeContext(this->Size[0] > 0 ? this->Size[0] : 300, this->Size[1] > 0 ? this->Size[1] : 300);
  return true;
}

void vtkLabOSMesaRenderWindow::DestroyContext()
{
  if (this->Context)
  {
    osmesa().destroyContext(static_cast<OSMesaContext>(this->Context));
    this->Context = nullptr;
  }
  this->Buffer.clear();
}

void vtkLabOSMesaRenderWindow::ResizeContext(int width, int height)
{
  this->Buffer.assign(static_cast<size_t>(width) * height * 4, 0);
  this->BufferSize[0] = width;
  this->BufferSize[1] = height;
  if (this->ContextIsCurrent())
  {
    this->Bind();
  }
}

bool vtkLabOSMesaRenderWindow::Bind()
{
  return osmesa().makeCurrent(static_cast<OSMesaContext>(this->Context), this->Buffer.data(), GL_UNSIGNED_BYTE,
    this->BufferSize[0], this->BufferSize[1]);
}

bool vtkLabOSMesaRenderWindow::MakeContextCurrent()
{
  return this->Context && (this->ContextIsCurrent() || this->Bind());
}

void vtkLabOSMesaRenderWindow::ReleaseContext()
{
  if (osmesa().makeCurrent)
  {
    osmesa().makeCurrent(nullptr, nullptr, 0, 0, 0);
  }
}

bool vtkLabOSMesaRenderWindow::ContextIsCurrent()
{
  return this->Context && osmesa().currentContext() == this->Context;
}
