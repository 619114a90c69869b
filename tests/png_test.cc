// telemetry/png: what is written is read back pixel for pixel, and a bad path is an error.
#include "telemetry/png.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

namespace {

std::filesystem::path tmp(const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() / "walksim-png-test";
  std::filesystem::create_directories(dir);
  return dir / name;
}

TEST(Png, ABgrImageReadsBackPixelForPixel) {
  cv::Mat img(37, 53, CV_8UC3);
  cv::randu(img, cv::Scalar::all(0), cv::Scalar::all(256));
  const std::string path = tmp("bgr.png").string();
  telemetry::writePng(path, img);
  const cv::Mat back = telemetry::readPng(path);
  ASSERT_EQ(back.type(), CV_8UC3);
  ASSERT_EQ(back.size(), img.size());
  EXPECT_EQ(cv::norm(back, img, cv::NORM_INF), 0);
  // the channels in their order: a pure blue pixel stays blue
  cv::Mat blue(2, 2, CV_8UC3, cv::Scalar(255, 0, 0));
  telemetry::writePng(path, blue);
  EXPECT_EQ(telemetry::readPng(path).at<cv::Vec3b>(1, 1), cv::Vec3b(255, 0, 0));
}

TEST(Png, AGreyImageReadsBackAsEqualChannels) {
  cv::Mat grey(8, 9, CV_8UC1);
  cv::randu(grey, cv::Scalar::all(0), cv::Scalar::all(256));
  const std::string path = tmp("grey.png").string();
  telemetry::writePng(path, grey);
  const cv::Mat back = telemetry::readPng(path);
  ASSERT_EQ(back.type(), CV_8UC3);
  for (int r = 0; r < grey.rows; ++r)
    for (int c = 0; c < grey.cols; ++c) {
      const uint8_t g = grey.at<uint8_t>(r, c);
      EXPECT_EQ(back.at<cv::Vec3b>(r, c), cv::Vec3b(g, g, g));
    }
}

TEST(Png, AMissingOrForeignFileReadsAsNothing) {
  EXPECT_TRUE(telemetry::readPng(tmp("none.png").string()).empty());
  const auto text = tmp("text.png");
  std::ofstream(text) << "not a png at all\n";
  EXPECT_TRUE(telemetry::readPng(text.string()).empty());
  // a PNG cut short: its signature, then nothing
  cv::Mat img(20, 20, CV_8UC3, cv::Scalar(1, 2, 3));
  const auto cut = tmp("cut.png");
  telemetry::writePng(cut.string(), img);
  std::filesystem::resize_file(cut, 40);
  EXPECT_TRUE(telemetry::readPng(cut.string()).empty());
}

TEST(Png, AnUnwritablePathOrAnUnsupportedImageIsAnErrorNamingThePath) {
  const cv::Mat img(4, 4, CV_8UC3, cv::Scalar(0, 0, 0));
  try {
    telemetry::writePng("/nonexistent-folder/x.png", img);
    FAIL() << "no error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent-folder/x.png"), std::string::npos) << e.what();
  }
  EXPECT_THROW(telemetry::writePng(tmp("f.png").string(), cv::Mat(4, 4, CV_32FC3)), std::runtime_error);
  EXPECT_THROW(telemetry::writePng(tmp("e.png").string(), cv::Mat()), std::runtime_error);
}

}  // namespace
