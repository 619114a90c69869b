// libwalksim_media.so: the H.264 encoder and the live window, by OpenCV's videoio and highgui
// (see telemetry/media.h for why they are a module).
#include <opencv2/highgui.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/videoio.hpp>

#include "telemetry/media.h"

namespace telemetry {
namespace {

class OpenCvVideo : public VideoEncoder {
 public:
  explicit OpenCvVideo(cv::VideoWriter&& w) : writer_(std::move(w)) {}
  void write(const cv::Mat& frame) override { writer_.write(frame); }
  void release() override { writer_.release(); }

 private:
  cv::VideoWriter writer_;
};

class OpenCvMedia : public Media {
 public:
  std::unique_ptr<VideoEncoder> openVideo(const std::string& path, double fps, cv::Size size) override {
    cv::VideoWriter w(path, cv::CAP_FFMPEG, cv::VideoWriter::fourcc('a', 'v', 'c', '1'), fps, size);
    if (!w.isOpened()) return nullptr;
    return std::make_unique<OpenCvVideo>(std::move(w));
  }
  void show(const std::string& window, const cv::Mat& image) override {
    if (window != open_) cv::namedWindow(window, cv::WINDOW_AUTOSIZE);
    open_ = window;
    cv::imshow(window, image);
    cv::waitKey(1);  // lets the window draw
  }
  void closeWindow(const std::string& window) override {
    if (window == open_) cv::destroyWindow(window);
    open_.clear();
  }
  bool encodeJpeg(const cv::Mat& image, int quality, std::vector<unsigned char>& out) override {
    return cv::imencode(".jpg", image, out, {cv::IMWRITE_JPEG_QUALITY, quality});
  }

 private:
  std::string open_;
};

}  // namespace
}  // namespace telemetry

extern "C" telemetry::Media* walksim_media() {
  static telemetry::OpenCvMedia m;
  return &m;
}
