#pragma once
// PNG files through libpng: the plots, the figures and the video's stills are written with it,
// and the tests read them back. OpenCV's image codecs would do the same but load 120 libraries
// (GDAL, DICOM, OpenEXR, ...) into every walksim process, a tenth of a second at each start.
#include <string>

#include <opencv2/core.hpp>

namespace telemetry {

// Writes an 8-bit BGR (CV_8UC3) or grey (CV_8UC1) image; throws std::runtime_error naming
// the path when it cannot.
void writePng(const std::string& path, const cv::Mat& image);

// Reads a PNG as an 8-bit BGR image (as cv::imread does); an empty Mat when the file is
// missing or not a PNG.
cv::Mat readPng(const std::string& path);

}  // namespace telemetry
