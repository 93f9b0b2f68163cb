#include "gpu/context.h"

#include <EGL/egl.h>
#include <EGL/eglext.h>

#include <cstdio>
#include <cstring>
#include <vector>

#include "gpu/gl.h"
#include "gpu/render_target.h"

namespace phong {

namespace {

const char* eglErrorName(EGLint e) {
  switch (e) {
    case EGL_SUCCESS:
      return "EGL_SUCCESS";
    case EGL_NOT_INITIALIZED:
      return "EGL_NOT_INITIALIZED";
    case EGL_BAD_ACCESS:
      return "EGL_BAD_ACCESS";
    case EGL_BAD_ALLOC:
      return "EGL_BAD_ALLOC";
    case EGL_BAD_ATTRIBUTE:
      return "EGL_BAD_ATTRIBUTE";
    case EGL_BAD_CONFIG:
      return "EGL_BAD_CONFIG";
    case EGL_BAD_CONTEXT:
      return "EGL_BAD_CONTEXT";
    case EGL_BAD_CURRENT_SURFACE:
      return "EGL_BAD_CURRENT_SURFACE";
    case EGL_BAD_DISPLAY:
      return "EGL_BAD_DISPLAY";
    case EGL_BAD_MATCH:
      return "EGL_BAD_MATCH";
    case EGL_BAD_NATIVE_PIXMAP:
      return "EGL_BAD_NATIVE_PIXMAP";
    case EGL_BAD_NATIVE_WINDOW:
      return "EGL_BAD_NATIVE_WINDOW";
    case EGL_BAD_PARAMETER:
      return "EGL_BAD_PARAMETER";
    case EGL_BAD_SURFACE:
      return "EGL_BAD_SURFACE";
    case EGL_CONTEXT_LOST:
      return "EGL_CONTEXT_LOST";
    default:
      return "unknown EGL error";
  }
}

std::string lastEglError() { return eglErrorName(eglGetError()); }

bool hasExtension(const char* list, const char* name) {
  if (list == nullptr) return false;
  const size_t n = std::strlen(name);
  for (const char* p = list; (p = std::strstr(p, name)) != nullptr; p += n)
    if ((p == list || p[-1] == ' ') && (p[n] == ' ' || p[n] == '\0')) return true;
  return false;
}

struct DisplayCandidate {
  const char* name;
  EGLDisplay display;
};

// The displays to try, best first: Mesa's surfaceless platform needs no display server at all.
std::vector<DisplayCandidate> candidateDisplays(std::string& tried) {
  std::vector<DisplayCandidate> out;
  const char* clientExtensions = eglQueryString(EGL_NO_DISPLAY, EGL_EXTENSIONS);
  if (hasExtension(clientExtensions, "EGL_MESA_platform_surfaceless") &&
      hasExtension(clientExtensions, "EGL_EXT_platform_base")) {
    auto getPlatformDisplay = reinterpret_cast<PFNEGLGETPLATFORMDISPLAYEXTPROC>(
        eglGetProcAddress("eglGetPlatformDisplayEXT"));
    EGLDisplay d = getPlatformDisplay != nullptr ? getPlatformDisplay(EGL_PLATFORM_SURFACELESS_MESA,
                                                                      EGL_DEFAULT_DISPLAY, nullptr)
                                                 : EGL_NO_DISPLAY;
    if (d != EGL_NO_DISPLAY)
      out.push_back({"EGL_PLATFORM_SURFACELESS_MESA", d});
    else
      tried += "EGL_PLATFORM_SURFACELESS_MESA: no EGL display; ";
  } else {
    tried += "EGL_PLATFORM_SURFACELESS_MESA: not offered by this EGL; ";
  }
  EGLDisplay d = eglGetDisplay(EGL_DEFAULT_DISPLAY);
  if (d != EGL_NO_DISPLAY)
    out.push_back({"EGL_DEFAULT_DISPLAY", d});
  else
    tried += "EGL_DEFAULT_DISPLAY: no EGL display; ";
  // EGL's device platform: a GPU (NVIDIA's driver, say) with no display server at all.
  if (hasExtension(clientExtensions, "EGL_EXT_platform_device") &&
      hasExtension(clientExtensions, "EGL_EXT_device_enumeration")) {
    auto queryDevices =
        reinterpret_cast<PFNEGLQUERYDEVICESEXTPROC>(eglGetProcAddress("eglQueryDevicesEXT"));
    auto getPlatformDisplay = reinterpret_cast<PFNEGLGETPLATFORMDISPLAYEXTPROC>(
        eglGetProcAddress("eglGetPlatformDisplayEXT"));
    EGLDeviceEXT devices[8];
    EGLint count = 0;
    if (queryDevices && getPlatformDisplay && queryDevices(8, devices, &count))
      for (EGLint i = 0; i < count; ++i)
        if (EGLDisplay dev = getPlatformDisplay(EGL_PLATFORM_DEVICE_EXT, devices[i], nullptr);
            dev != EGL_NO_DISPLAY)
          out.push_back({"EGL_PLATFORM_DEVICE_EXT", dev});
  } else {
    tried += "EGL_PLATFORM_DEVICE_EXT: not offered by this EGL; ";
  }
  return out;
}

}  // namespace

struct GlContext::State {
  EGLDisplay display = EGL_NO_DISPLAY;
  EGLContext context = EGL_NO_CONTEXT;
  std::optional<RenderTarget> target;

  ~State() {
    if (context != EGL_NO_CONTEXT) {
      // The GL objects go first, while their context is still current.
      eglMakeCurrent(display, EGL_NO_SURFACE, EGL_NO_SURFACE, context);
      target.reset();
      eglMakeCurrent(display, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
      eglDestroyContext(display, context);
    }
    // Not eglTerminate: the display is shared by every context of the process.
  }

  // A current ES 3.0 context on `d`, or the reason there is none.
  std::string open(EGLDisplay d) {
    EGLint major = 0, minor = 0;
    if (!eglInitialize(d, &major, &minor)) return "eglInitialize failed (" + lastEglError() + ")";
    display = d;
    if (!eglBindAPI(EGL_OPENGL_ES_API))
      return "eglBindAPI(EGL_OPENGL_ES_API) failed (" + lastEglError() + ")";
    // No surface is made: SURFACE_TYPE 0 accepts configs of any surface type.
    const EGLint configAttribs[] = {EGL_RENDERABLE_TYPE,
                                    EGL_OPENGL_ES3_BIT,
                                    EGL_SURFACE_TYPE,
                                    0,
                                    EGL_RED_SIZE,
                                    8,
                                    EGL_GREEN_SIZE,
                                    8,
                                    EGL_BLUE_SIZE,
                                    8,
                                    EGL_NONE};
    EGLConfig config = nullptr;
    EGLint count = 0;
    if (!eglChooseConfig(d, configAttribs, &config, 1, &count) || count < 1)
      return "no EGL config for OpenGL ES 3 (" + lastEglError() + ")";
    const EGLint contextAttribs[] = {EGL_CONTEXT_MAJOR_VERSION, 3, EGL_CONTEXT_MINOR_VERSION, 0,
                                     EGL_NONE};
    context = eglCreateContext(d, config, EGL_NO_CONTEXT, contextAttribs);
    if (context == EGL_NO_CONTEXT)
      return "OpenGL ES 3.0 context creation failed (" + lastEglError() + ")";
    if (!eglMakeCurrent(d, EGL_NO_SURFACE, EGL_NO_SURFACE, context))
      return "eglMakeCurrent without a surface failed (" + lastEglError() +
             "; EGL_KHR_surfaceless_context is needed)";
    return {};
  }

  std::string makeFramebuffer(int w, int h) {
    std::string error;
    target = RenderTarget::create({w, h, ColourAttachment::Rgba8, DepthAttachment::Depth24}, error);
    if (target) target->bind();
    return error;
  }
};

GlContext::GlContext(std::unique_ptr<State> state) : state_(std::move(state)) {}
GlContext::GlContext(GlContext&&) noexcept = default;
GlContext& GlContext::operator=(GlContext&&) noexcept = default;
GlContext::~GlContext() = default;

std::optional<GlContext> GlContext::createHeadless(int width, int height, std::string& error) {
  error.clear();
  if (width <= 0 || height <= 0) {
    error = "bad framebuffer size " + std::to_string(width) + "x" + std::to_string(height);
    return std::nullopt;
  }
  std::string tried;
  for (const DisplayCandidate& candidate : candidateDisplays(tried)) {
    auto state = std::make_unique<State>();
    std::string why = state->open(candidate.display);
    if (why.empty()) {
      why = state->makeFramebuffer(width, height);
      if (why.empty()) return GlContext(std::move(state));
    }
    tried += std::string(candidate.name) + ": " + why + "; ";
  }
  if (tried.size() >= 2) tried.resize(tried.size() - 2);
  error = "no headless OpenGL ES 3.0 context (tried " + tried + ")";
  return std::nullopt;
}

int GlContext::width() const { return state_->target->width(); }
int GlContext::height() const { return state_->target->height(); }
const RenderTarget& GlContext::target() const { return *state_->target; }

bool GlContext::makeCurrent() {
  if (!eglMakeCurrent(state_->display, EGL_NO_SURFACE, EGL_NO_SURFACE, state_->context))
    return false;
  glBindFramebuffer(GL_FRAMEBUFFER, state_->target->framebuffer());
  return true;
}

std::string GlContext::description() const {
  auto str = [](GLenum name) {
    const GLubyte* s = glGetString(name);
    return s ? std::string(reinterpret_cast<const char*>(s)) : std::string("?");
  };
  return str(GL_VERSION) + " (" + str(GL_RENDERER) + ")";
}

}  // namespace phong
