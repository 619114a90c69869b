#pragma once
// What walksim borrows from OpenCV's video and window libraries: the H.264 encoder (videoio,
// through FFmpeg), the live window (highgui) and JPEG (imgcodecs, for `walksim serve`'s frames). They are a module of their own,
// libwalksim_media.so beside the walksim binary (telemetry/media/), loaded the first time a
// run asks for a video or a window: linked into walksim they would load 240 libraries
// (GStreamer, FFmpeg, Qt, GDAL, ...) at every start, a fifth of a second each time.
#include <memory>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

namespace telemetry {

class VideoEncoder {
 public:
  virtual ~VideoEncoder() = default;
  virtual void write(const cv::Mat& bgr_frame) = 0;
  virtual void release() = 0;  // writes the index and closes the file
};

class Media {
 public:
  virtual ~Media() = default;
  // An H.264 (avc1) MP4 encoder writing `path`; null when OpenCV cannot write one there.
  virtual std::unique_ptr<VideoEncoder> openVideo(const std::string& path, double fps, cv::Size size) = 0;
  // Shows the image in the window of that name, opening it the first time.
  virtual void show(const std::string& window, const cv::Mat& bgr_image) = 0;
  virtual void closeWindow(const std::string& window) = 0;
  // The image as a JPEG file's bytes (quality 0..100) into `out`; false when it cannot.
  virtual bool encodeJpeg(const cv::Mat& bgr_image, int quality, std::vector<unsigned char>& out) = 0;
};

// The module, loaded once (and kept); throws RenderError naming the file and why when it
// cannot be loaded.
Media& media();

}  // namespace telemetry

// The module's one entry point.
extern "C" telemetry::Media* walksim_media();
