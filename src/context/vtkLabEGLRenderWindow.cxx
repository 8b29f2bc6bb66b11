#include "vtkLabEGLRenderWindow.h"


#include <vtkObjectFactory.h>

#include <EGL/egl.h>
#include <EGL/eglext.h>

#include <dlfcn.h>

#include <cstring>

vtkStandardNewMacro(vtkLabEGLRenderWindow);

void vtkLabEGLRenderWindow::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Display: " << this->Display << "\n";
  os << indent << "Surface: " << this->Surface << "\n";
  os << indent << "Context: " << this->Context << "\n";
}

namespace
{
std::string eglError(const char* call)
{
  char code[16];
  std::snprintf(code, sizeof code, "0x%04X", eglGetError());
  return std::string(call) + " failed (EGL error " + code + ")";
}

bool hasExtension(const char* list, const char* name)
{
  return list && std::strstr(list, name) != nullptr;
}

// Mesa's surfaceless platform first (llvmpipe, no server); else the first EGL device.
EGLDisplay openDisplay()
{
  const char* clientExtensions = eglQueryString(EGL_NO_DISPLAY, EGL_EXTENSIONS);
  auto getPlatformDisplay =
    reinterpret_cast<PFNEGLGETPLATFORMDISPLAYEXTPROC>(eglGetProcAddress("eglGetPlatformDisplayEXT"));
  if (!getPlatformDisplay)
  {
    return EGL_NO_DISPLAY;
  }
  if (hasExtension(clientExtensions, "EGL_MESA_platform_surfaceless"))
  {
    EGLDisplay display = getPlatformDisplay(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
    if (display != EGL_NO_DISPLAY && eglInitialize(display, nullptr, nullptr))
    {
      return display;
    }
  }
  auto queryDevices = reinterpret_cast<PFNEGLQUERYDEVICESEXTPROC>(eglGetProcAddress("eglQueryDevicesEXT"));
  EGLDeviceEXT device = nullptr;
  EGLint count = 0;
  if (queryDevices && queryDevices(1, &device, &count) && count > 0)
  {
    EGLDisplay display = getPlatformDisplay(EGL_PLATFORM_DEVICE_EXT, device, nullptr);
    if (display != EGL_NO_DISPLAY && eglInitialize(display, nullptr, nullptr))
    {
      return display;
    }
  }
  return EGL_NO_DISPLAY;
}
}

vtkLabEGLRenderWindow::~vtkLabEGLRenderWindow()
{
  this->Shutdown();
}

bool vtkLabEGLRenderWindow::CreateContext(std::string& why)
{
  EGLDisplay display = openDisplay();
  if (display == EGL_NO_DISPLAY)
  {
    why = "no EGL display could be opened (neither the surfaceless platform nor a device)";
    return false;
  }
  this->Display = display;
  if (!eglBindAPI(EGL_OPENGL_API))
  {
    why = eglError("eglBindAPI(EGL_OPENGL_API)");
    return false;
  }
  const EGLint configAttributes[] = { EGL_SURFACE_TYPE, EGL_PBUFFER_BIT, EGL_RED_SIZE, 8, EGL_GREEN_SIZE, 8,
    EGL_BLUE_SIZE, 8, EGL_ALPHA_SIZE, 8, EGL_DEPTH_SIZE, 24, EGL_RENDERABLE_TYPE, EGL_OPENGL_BIT, EGL_NONE };
  EGLConfig config = nullptr;
  EGLint configCount = 0;
  if (!eglChooseConfig(display, configAttributes, &config, 1, &configCount) || configCount < 1)
  {
    why = "no EGL config with RGBA8, depth 24 and desktop OpenGL";
    return false;
  }
  const EGLint pbufferAttributes[] = { EGL_WIDTH, 1, EGL_HEIGHT, 1, EGL_NONE };
  this->Surface = eglCreatePbufferSurface(display, config, pbufferAttributes);
  if (this->Surface == EGL_NO_SURFACE)
  {
    why = eglError("eglCreatePbufferSurface");
    return false;
  }
  const EGLint contextAttributes[] = { EGL_CONTEXT_MAJOR_VERSION, 3, EGL_CONTEXT_MINOR_VERSION, 2,
    EGL_CONTEXT_OPENGL_PROFILE_MASK, EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT, EGL_NONE };
  this->Context = eglCreateContext(display, config, EGL_NO_CONTEXT, contextAttributes);
  if (this->Context == EGL_NO_CONTEXT)
  {
    why = eglError("eglCreateContext(OpenGL 3.2 core)");
    return false;
  }
  return true;
}

void vtkLabEGLRenderWindow::DestroyContext()
{
  if (this->Context)
  {
    eglDestroyContext(this->Display, this->Context);
  }
  if (this->Surface)
  {
    eglDestroySurface(this->Display, this->Surface);
  }
  if (this->Display)
  {
    eglTerminate(this->Display);
  }
  this->Display = this->Surface = this->Context = nullptr;
}

bool vtkLabEGLRenderWindow::MakeContextCurrent()
{
  if (this->ContextIsCurrent())
  {
    return true;
  }
  // glvnd lets a thread hold one API's current context: a GLX one must let go first.
  using CurrentContext = void* (*)();
  using CurrentDisplay = void* (*)();
  using MakeCurrent = int (*)(void*, unsigned long, void*);
  static const auto glxContext = reinterpret_cast<CurrentContext>(dlsym(RTLD_DEFAULT, "glXGetCurrentContext"));
  static const auto glxDisplay = reinterpret_cast<CurrentDisplay>(dlsym(RTLD_DEFAULT, "glXGetCurrentDisplay"));
  static const auto glxMakeCurrent = reinterpret_cast<MakeCurrent>(dlsym(RTLD_DEFAULT, "glXMakeCurrent"));
  if (glxContext && glxDisplay && glxMakeCurrent && glxContext())
  {
    glxMakeCurrent(glxDisplay(), 0, nullptr);
  }
  return eglBindAPI(EGL_OPENGL_API) && eglMakeCurrent(this->Display, this->Surface, this->Surface, this->Context);
}

void vtkLabEGLRenderWindow::ReleaseContext()
{
  eglMakeCurrent(this->Display, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
}

bool vtkLabEGLRenderWindow::ContextIsCurrent()
{
  return this->Context && eglGetCurrentContext() == this->Context;
}
