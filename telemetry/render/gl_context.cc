#include "telemetry/render/gl_context.h"

#define GL_GLEXT_PROTOTYPES
#include <EGL/egl.h>
#include <EGL/eglext.h>

#include <cstdlib>
#include <GL/gl.h>
#include <GL/glext.h>

#include <opencv2/imgproc.hpp>

namespace telemetry {
namespace {

std::string eglError(const char* what) {
  char buf[128];
  std::snprintf(buf, sizeof buf, "%s failed (EGL error 0x%04x)", what, eglGetError());
  return buf;
}

// A headless display: Mesa's surfaceless platform, else the first EGL device (a GPU driver's
// way, e.g. NVIDIA's); WALKSIM_EGL_PLATFORM=device asks for the device one first. Null if none.
EGLDisplay headlessDisplay() {
  const auto getDisplay = reinterpret_cast<PFNEGLGETPLATFORMDISPLAYEXTPROC>(eglGetProcAddress("eglGetPlatformDisplayEXT"));
  if (!getDisplay) return EGL_NO_DISPLAY;
  auto initialised = [](EGLDisplay d) {
    EGLint major = 0, minor = 0;
    return d != EGL_NO_DISPLAY && eglInitialize(d, &major, &minor) ? d : EGL_NO_DISPLAY;
  };
  auto surfaceless = [&] { return initialised(getDisplay(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr)); };
  auto device = [&]() -> EGLDisplay {
    const auto query = reinterpret_cast<PFNEGLQUERYDEVICESEXTPROC>(eglGetProcAddress("eglQueryDevicesEXT"));
    EGLDeviceEXT devices[8];
    EGLint n = 0;
    if (!query || !query(8, devices, &n)) return EGL_NO_DISPLAY;
    for (EGLint k = 0; k < n; ++k)
      if (EGLDisplay d = initialised(getDisplay(EGL_PLATFORM_DEVICE_EXT, devices[k], nullptr)); d != EGL_NO_DISPLAY)
        return d;
    return EGL_NO_DISPLAY;
  };
  const char* want = std::getenv("WALKSIM_EGL_PLATFORM");
  if (want && std::string(want) == "device") {
    const EGLDisplay d = device();
    return d != EGL_NO_DISPLAY ? d : surfaceless();
  }
  const EGLDisplay d = surfaceless();
  return d != EGL_NO_DISPLAY ? d : device();
}

}  // namespace

GlContext::GlContext(int width, int height, int samples) : w_(width), h_(height) {
  if (width <= 0 || height <= 0 || width > 8192 || height > 8192)
    throw RenderError("render: image size " + std::to_string(width) + "x" + std::to_string(height) +
                      ": expected 1 to 8192 pixels a side");
  const EGLDisplay d = headlessDisplay();
  if (d == EGL_NO_DISPLAY)
    throw RenderError("render: no EGL device for headless rendering: neither Mesa's surfaceless platform nor an EGL "
                      "device answered (" + eglError("eglInitialize") + "; on a CPU Debian's libegl-mesa0 and "
                      "libgl1-mesa-dri render it, on a GPU its driver's EGL)");
  display_ = d;
  if (!eglBindAPI(EGL_OPENGL_API)) throw RenderError("render: " + eglError("eglBindAPI(OpenGL)"));
  const EGLint attrs[] = {EGL_CONTEXT_MAJOR_VERSION, 3, EGL_CONTEXT_MINOR_VERSION, 3, EGL_CONTEXT_OPENGL_PROFILE_MASK,
                          EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT, EGL_NONE};
  EGLContext c = eglCreateContext(d, EGL_NO_CONFIG_KHR, EGL_NO_CONTEXT, attrs);
  if (c == EGL_NO_CONTEXT) throw RenderError("render: " + eglError("an OpenGL 3.3 core context"));
  context_ = c;
  if (!eglMakeCurrent(d, EGL_NO_SURFACE, EGL_NO_SURFACE, c)) throw RenderError("render: " + eglError("eglMakeCurrent"));
  renderer_ = reinterpret_cast<const char*>(glGetString(GL_RENDERER));

  GLint max_samples = 0;
  glGetIntegerv(GL_MAX_SAMPLES, &max_samples);
  samples = std::max(1, std::min(samples, static_cast<int>(max_samples)));
  // the image read back: colour; with multisampling a second framebuffer is drawn into and
  // resolved into this one, else this one is drawn into and has the depth and stencil too
  glGenRenderbuffers(1, &color_);
  glBindRenderbuffer(GL_RENDERBUFFER, color_);
  glRenderbufferStorage(GL_RENDERBUFFER, GL_RGBA8, w_, h_);
  glGenFramebuffers(1, &fbo_);
  glBindFramebuffer(GL_FRAMEBUFFER, fbo_);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, color_);
  glGenRenderbuffers(1, &msaa_depth_);
  glBindRenderbuffer(GL_RENDERBUFFER, msaa_depth_);
  if (samples == 1) {
    glRenderbufferStorage(GL_RENDERBUFFER, GL_DEPTH24_STENCIL8, w_, h_);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_STENCIL_ATTACHMENT, GL_RENDERBUFFER, msaa_depth_);
    if (glCheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE)
      throw RenderError("render: the framebuffer is incomplete");
    msaa_fbo_ = fbo_;
    return;
  }
  glRenderbufferStorageMultisample(GL_RENDERBUFFER, samples, GL_DEPTH24_STENCIL8, w_, h_);
  if (glCheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE)
    throw RenderError("render: the resolve framebuffer is incomplete");
  glGenRenderbuffers(1, &msaa_color_);
  glBindRenderbuffer(GL_RENDERBUFFER, msaa_color_);
  glRenderbufferStorageMultisample(GL_RENDERBUFFER, samples, GL_RGBA8, w_, h_);
  glGenFramebuffers(1, &msaa_fbo_);
  glBindFramebuffer(GL_FRAMEBUFFER, msaa_fbo_);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, msaa_color_);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_STENCIL_ATTACHMENT, GL_RENDERBUFFER, msaa_depth_);
  if (glCheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE)
    throw RenderError("render: the multisampled framebuffer is incomplete");
}

GlContext::~GlContext() {
  if (context_) {
    if (msaa_fbo_ != fbo_) glDeleteFramebuffers(1, &msaa_fbo_);
    glDeleteFramebuffers(1, &fbo_);
    glDeleteRenderbuffers(1, &msaa_color_);
    glDeleteRenderbuffers(1, &msaa_depth_);
    glDeleteRenderbuffers(1, &color_);
    eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
    eglDestroyContext(display_, context_);
  }
  // the display stays initialised: other contexts of this process may be using it
}

void GlContext::begin() {
  eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, context_);
  glBindFramebuffer(GL_FRAMEBUFFER, msaa_fbo_);
  glViewport(0, 0, w_, h_);
}

void GlContext::finish() { glFinish(); }

void GlContext::readBack(cv::Mat& bgr) {
  if (msaa_fbo_ != fbo_) {
    glBindFramebuffer(GL_READ_FRAMEBUFFER, msaa_fbo_);
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, fbo_);
    glBlitFramebuffer(0, 0, w_, h_, 0, 0, w_, h_, GL_COLOR_BUFFER_BIT, GL_NEAREST);
  }
  glBindFramebuffer(GL_READ_FRAMEBUFFER, fbo_);
  // BGRA is the rasteriser's own layout: read as it is, drop alpha on our side
  bgra_.create(h_, w_, CV_8UC4);
  glPixelStorei(GL_PACK_ALIGNMENT, 4);
  glReadPixels(0, 0, w_, h_, GL_BGRA, GL_UNSIGNED_BYTE, bgra_.data);
  cv::cvtColor(bgra_, bgr, cv::COLOR_BGRA2BGR);
}

}  // namespace telemetry
