#include "safeite/render/gl_context.hpp"

#include <EGL/egl.h>
#include <EGL/eglext.h>
#include <dlfcn.h>

#include <cstdio>
#include <string>

namespace safeite::render {

namespace {

constexpr const char* kPackages = "apt-get install libegl1 libegl-mesa0 libgl1-mesa-dri";

template <typename F>
F symbol(void* lib, const char* name) {
  void* p = dlsym(lib, name);
  if (p == nullptr) throw RenderError(std::string("libEGL.so.1 has no ") + name + " (" + kPackages + ")");
  return reinterpret_cast<F>(p);
}

}  // namespace

struct HeadlessContext::Egl {
  void* lib = nullptr;
  EGLDisplay display = EGL_NO_DISPLAY;
  EGLContext context = EGL_NO_CONTEXT;
  decltype(&eglGetError) get_error = nullptr;
  decltype(&eglMakeCurrent) make_current = nullptr;
  decltype(&eglDestroyContext) destroy_context = nullptr;
  decltype(&eglTerminate) terminate = nullptr;

  std::string failure(const char* what) const {
    char code[16];
    std::snprintf(code, sizeof code, "0x%04x", static_cast<unsigned>(get_error()));
    return std::string("no headless OpenGL: ") + what + " failed (EGL error " + code +
           "); software rendering needs Mesa's EGL and DRI drivers: " + kPackages;
  }
};

HeadlessContext::HeadlessContext() : egl_(new Egl) {
  Egl& e = *egl_;
  try {
    e.lib = dlopen("libEGL.so.1", RTLD_NOW | RTLD_LOCAL);
    if (e.lib == nullptr)
      throw RenderError(std::string("no headless OpenGL: cannot load libEGL.so.1: ") + kPackages);
    const auto get_proc = symbol<decltype(&eglGetProcAddress)>(e.lib, "eglGetProcAddress");
    const auto initialize = symbol<decltype(&eglInitialize)>(e.lib, "eglInitialize");
    const auto choose_config = symbol<decltype(&eglChooseConfig)>(e.lib, "eglChooseConfig");
    const auto bind_api = symbol<decltype(&eglBindAPI)>(e.lib, "eglBindAPI");
    const auto create_context = symbol<decltype(&eglCreateContext)>(e.lib, "eglCreateContext");
    e.get_error = symbol<decltype(&eglGetError)>(e.lib, "eglGetError");
    e.make_current = symbol<decltype(&eglMakeCurrent)>(e.lib, "eglMakeCurrent");
    e.destroy_context = symbol<decltype(&eglDestroyContext)>(e.lib, "eglDestroyContext");
    e.terminate = symbol<decltype(&eglTerminate)>(e.lib, "eglTerminate");

    const auto get_platform_display =
        reinterpret_cast<PFNEGLGETPLATFORMDISPLAYEXTPROC>(get_proc("eglGetPlatformDisplayEXT"));
    if (get_platform_display == nullptr)
      throw RenderError(std::string("no headless OpenGL: EGL lacks eglGetPlatformDisplayEXT (") + kPackages +
                        ")");
    e.display = get_platform_display(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
    if (e.display == EGL_NO_DISPLAY) throw RenderError(e.failure("eglGetPlatformDisplayEXT(surfaceless)"));
    EGLint major = 0, minor = 0;
    if (initialize(e.display, &major, &minor) != EGL_TRUE) {
      e.display = EGL_NO_DISPLAY;
      throw RenderError(e.failure("eglInitialize"));
    }
    const EGLint attributes[] = {EGL_RED_SIZE,
                                 8,
                                 EGL_GREEN_SIZE,
                                 8,
                                 EGL_BLUE_SIZE,
                                 8,
                                 EGL_ALPHA_SIZE,
                                 8,
                                 EGL_DEPTH_SIZE,
                                 24,
                                 EGL_STENCIL_SIZE,
                                 8,
                                 EGL_COLOR_BUFFER_TYPE,
                                 EGL_RGB_BUFFER,
                                 EGL_SURFACE_TYPE,
                                 EGL_PBUFFER_BIT,
                                 EGL_RENDERABLE_TYPE,
                                 EGL_OPENGL_BIT,
                                 EGL_NONE};
    EGLConfig config = nullptr;
    EGLint count = 0;
    if (choose_config(e.display, attributes, &config, 1, &count) != EGL_TRUE || count < 1)
      throw RenderError(e.failure("eglChooseConfig (RGBA8, depth 24, OpenGL)"));
    if (bind_api(EGL_OPENGL_API) != EGL_TRUE) throw RenderError(e.failure("eglBindAPI(OpenGL)"));
    e.context = create_context(e.display, config, EGL_NO_CONTEXT, nullptr);
    if (e.context == EGL_NO_CONTEXT) throw RenderError(e.failure("eglCreateContext"));
    if (e.make_current(e.display, EGL_NO_SURFACE, EGL_NO_SURFACE, e.context) != EGL_TRUE)
      throw RenderError(e.failure("eglMakeCurrent (no surface)"));
  } catch (...) {
    close(egl_);
    throw;
  }
}

HeadlessContext::~HeadlessContext() { close(egl_); }

void HeadlessContext::close(Egl*& egl) {
  if (egl == nullptr) return;
  Egl& e = *egl;
  if (e.display != EGL_NO_DISPLAY) {
    e.make_current(e.display, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
    if (e.context != EGL_NO_CONTEXT) e.destroy_context(e.display, e.context);
    e.terminate(e.display);
  }
  // libEGL stays loaded: Mesa registers exit handlers, and unloading it under them crashes.
  delete egl;
  egl = nullptr;
}

}  // namespace safeite::render
