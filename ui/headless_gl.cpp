#include "headless_gl.h"

#include <stdexcept>
#include <vector>

#include <dlfcn.h>

#include <EGL/egl.h>
#include <EGL/eglext.h>
#include <GL/osmesa.h>

namespace tc {

namespace {

// OSMesa is opened at run time, with its symbols kept local: it exports the whole GL API, which
// must not shadow the libGL that the window's GLX context uses in the same process.
struct OsMesaApi {
  decltype(&OSMesaCreateContextAttribs) createContextAttribs = nullptr;
  decltype(&OSMesaMakeCurrent) makeCurrent = nullptr;
  decltype(&OSMesaDestroyContext) destroyContext = nullptr;
  decltype(&OSMesaGetProcAddress) getProcAddress = nullptr;
  static const OsMesaApi& get() {
    static const OsMesaApi api = [] {
      OsMesaApi a;
      void* lib = dlopen("libOSMesa.so.8", RTLD_NOW | RTLD_LOCAL);
      if (!lib) lib = dlopen("libOSMesa.so", RTLD_NOW | RTLD_LOCAL);
      if (!lib) return a;
      a.createContextAttribs = reinterpret_cast<decltype(a.createContextAttribs)>(dlsym(lib, "OSMesaCreateContextAttribs"));
      a.makeCurrent = reinterpret_cast<decltype(a.makeCurrent)>(dlsym(lib, "OSMesaMakeCurrent"));
      a.destroyContext = reinterpret_cast<decltype(a.destroyContext)>(dlsym(lib, "OSMesaDestroyContext"));
      a.getProcAddress = reinterpret_cast<decltype(a.getProcAddress)>(dlsym(lib, "OSMesaGetProcAddress"));
      return a;
    }();
    return api;
  }
  bool ok() const { return createContextAttribs && makeCurrent && destroyContext && getProcAddress; }
};

class OsMesaContext final : public HeadlessGl {
 public:
  OsMesaContext() {
    const OsMesaApi& api = OsMesaApi::get();
    if (!api.ok()) throw std::runtime_error("OSMesa: libOSMesa.so.8 not found (Debian package libosmesa6)");
    const int attribs[] = {OSMESA_FORMAT, OSMESA_RGBA, OSMESA_DEPTH_BITS, 0, OSMESA_PROFILE, OSMESA_CORE_PROFILE,
                           OSMESA_CONTEXT_MAJOR_VERSION, 3, OSMESA_CONTEXT_MINOR_VERSION, 3, 0};
    context_ = api.createContextAttribs(attribs, nullptr);
    if (!context_) throw std::runtime_error("OSMesa: cannot create an OpenGL 3.3 core context");
    // We draw into our own framebuffer object; OSMesa still wants a buffer to be current.
    buffer_.resize(16 * 16 * 4);
    if (!api.makeCurrent(context_, buffer_.data(), GL_UNSIGNED_BYTE, 16, 16)) {
      api.destroyContext(context_);
      throw std::runtime_error("OSMesa: cannot make the context current");
    }
    gl_.load([](const char* name) { return reinterpret_cast<void*>(OsMesaApi::get().getProcAddress(name)); });
  }
  ~OsMesaContext() override { OsMesaApi::get().destroyContext(context_); }

 private:
  OSMesaContext context_ = nullptr;
  std::vector<unsigned char> buffer_;
};

class EglContext final : public HeadlessGl {
 public:
  EglContext() {
    const auto getPlatformDisplay = reinterpret_cast<PFNEGLGETPLATFORMDISPLAYEXTPROC>(eglGetProcAddress("eglGetPlatformDisplayEXT"));
    if (getPlatformDisplay) display_ = getPlatformDisplay(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
    if (display_ == EGL_NO_DISPLAY) display_ = eglGetDisplay(EGL_DEFAULT_DISPLAY);
    EGLint major = 0, minor = 0;
    if (display_ == EGL_NO_DISPLAY || !eglInitialize(display_, &major, &minor))
      throw std::runtime_error("EGL: no display (error " + std::to_string(eglGetError()) + ")");
    if (!eglBindAPI(EGL_OPENGL_API)) fail("EGL: desktop OpenGL is not available");
    // We draw into our own framebuffer object: any config that renders OpenGL will do (a
    // surfaceless display offers pbuffer configs only), or none where EGL allows it.
    const EGLint configAttribs[] = {EGL_RENDERABLE_TYPE, EGL_OPENGL_BIT, EGL_SURFACE_TYPE, EGL_PBUFFER_BIT, EGL_NONE};
    EGLConfig config = nullptr;  // EGL_NO_CONFIG_KHR
    EGLint count = 0;
    if (!eglChooseConfig(display_, configAttribs, &config, 1, &count) || count < 1) config = nullptr;
    const EGLint contextAttribs[] = {EGL_CONTEXT_MAJOR_VERSION, 3, EGL_CONTEXT_MINOR_VERSION, 3, EGL_CONTEXT_OPENGL_PROFILE_MASK,
                                     EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT, EGL_NONE};
    context_ = eglCreateContext(display_, config, EGL_NO_CONTEXT, contextAttribs);
    if (context_ == EGL_NO_CONTEXT) fail("EGL: cannot create an OpenGL 3.3 core context");
    if (!eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, context_)) fail("EGL: cannot make the context current (surfaceless)");
    gl_.load([](const char* name) { return reinterpret_cast<void*>(eglGetProcAddress(name)); });
  }
  ~EglContext() override { release(); }

 private:
  [[noreturn]] void fail(const std::string& what) {
    const EGLint e = eglGetError();
    release();
    throw std::runtime_error(what + " (error " + std::to_string(e) + ")");
  }
  void release() {
    if (display_ == EGL_NO_DISPLAY) return;
    eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
    if (context_ != EGL_NO_CONTEXT) eglDestroyContext(display_, context_);
    // The display stays initialised (there is one per process, and initialising it again is a
    // no-op): terminating it unloads Mesa's driver, whose per-process allocations then show up
    // under LeakSanitizer as leaks from an unknown module that no suppression can name.
    display_ = EGL_NO_DISPLAY;
  }
  EGLDisplay display_ = EGL_NO_DISPLAY;
  EGLContext context_ = EGL_NO_CONTEXT;
};

}  // namespace

std::unique_ptr<HeadlessGl> HeadlessGl::create(HeadlessBackend backend) {
  if (backend == HeadlessBackend::Egl) return std::make_unique<EglContext>();
  return std::make_unique<OsMesaContext>();
}

std::string HeadlessGl::renderer() const {
  const auto* s = reinterpret_cast<const char*>(gl_.GetString(GL_RENDERER));
  return s ? s : "unknown";
}

}  // namespace tc
