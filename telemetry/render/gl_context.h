#pragma once
// A headless OpenGL 3.3 core context through EGL's surfaceless platform (Mesa's llvmpipe on a
// CPU, the same code on a GPU), rendering into a multisampled framebuffer object resolved and
// read back into an OpenCV image. No display, no window.
#include <stdexcept>
#include <string>

#include <opencv2/core.hpp>

namespace telemetry {

struct RenderError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

class GlContext {
 public:
  // Throws RenderError saying what is missing (no EGL device, no OpenGL 3.3 core).
  GlContext(int width, int height, int samples = 4);
  ~GlContext();
  GlContext(const GlContext&) = delete;
  GlContext& operator=(const GlContext&) = delete;

  // Binds the multisampled framebuffer for drawing.
  void begin();
  // Waits until the drawing is done (for timing its parts apart).
  void finish();
  // Resolves it and reads the image into `bgr` (CV_8UC3, top row first).
  void readBack(cv::Mat& bgr);
  int width() const { return w_; }
  int height() const { return h_; }
  const std::string& renderer() const { return renderer_; }

 private:
  int w_, h_;
  void* display_ = nullptr;
  void* context_ = nullptr;
  unsigned msaa_fbo_ = 0, msaa_color_ = 0, msaa_depth_ = 0, fbo_ = 0, color_ = 0;
  std::string renderer_;
  cv::Mat bgra_;
};

}  // namespace telemetry
