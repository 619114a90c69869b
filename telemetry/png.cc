#include "telemetry/png.h"

#include <cstdio>
#include <stdexcept>
#include <vector>

#include <png.h>

namespace telemetry {
namespace {

// libpng reports an error by a longjmp back to the setjmp: nothing with a destructor lives
// between the two, so the rows and the image belong to the caller.
bool encode(std::FILE* f, const cv::Mat& image, std::vector<png_bytep>& rows) {
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
  if (!png) return false;
  png_infop info = png_create_info_struct(png);
  if (!info || setjmp(png_jmpbuf(png))) {
    png_destroy_write_struct(&png, &info);
    return false;
  }
  png_init_io(png, f);
  png_set_compression_level(png, 3);  // as OpenCV's default: fast, and the plots are flat colour
  const int colour = image.channels() == 1 ? PNG_COLOR_TYPE_GRAY : PNG_COLOR_TYPE_RGB;
  png_set_IHDR(png, info, static_cast<png_uint_32>(image.cols), static_cast<png_uint_32>(image.rows), 8, colour,
               PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
  png_write_info(png, info);
  if (image.channels() == 3) png_set_bgr(png);
  png_write_image(png, rows.data());
  png_write_end(png, nullptr);
  png_destroy_write_struct(&png, &info);
  return true;
}

bool decode(std::FILE* f, cv::Mat& out, std::vector<png_bytep>& rows) {
  png_structp png = png_create_read_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
  if (!png) return false;
  png_infop info = png_create_info_struct(png);
  if (!info || setjmp(png_jmpbuf(png))) {
    png_destroy_read_struct(&png, &info, nullptr);
    return false;
  }
  png_init_io(png, f);
  png_read_info(png, info);
  // whatever it holds, as 8-bit BGR
  png_set_strip_16(png);
  png_set_palette_to_rgb(png);
  png_set_expand_gray_1_2_4_to_8(png);
  png_set_gray_to_rgb(png);
  png_set_strip_alpha(png);
  png_set_bgr(png);
  png_read_update_info(png, info);
  const int w = static_cast<int>(png_get_image_width(png, info)), h = static_cast<int>(png_get_image_height(png, info));
  out.create(h, w, CV_8UC3);
  rows.resize(static_cast<size_t>(h));
  for (int r = 0; r < h; ++r) rows[static_cast<size_t>(r)] = out.ptr(r);
  png_read_image(png, rows.data());
  png_read_end(png, nullptr);
  png_destroy_read_struct(&png, &info, nullptr);
  return true;
}

}  // namespace

void writePng(const std::string& path, const cv::Mat& image) {
  if (image.empty() || image.depth() != CV_8U || (image.channels() != 3 && image.channels() != 1))
    throw std::runtime_error(path + ": cannot write the image: expected 8-bit BGR or grey pixels");
  std::vector<png_bytep> rows(static_cast<size_t>(image.rows));
  for (int r = 0; r < image.rows; ++r) rows[static_cast<size_t>(r)] = const_cast<png_bytep>(image.ptr(r));
  std::FILE* f = std::fopen(path.c_str(), "wb");
  if (!f) throw std::runtime_error(path + ": cannot write the image");
  const bool written = encode(f, image, rows) && std::fflush(f) == 0 && !std::ferror(f);
  const bool closed = std::fclose(f) == 0;  // a full disk may say so only here
  if (!written || !closed) throw std::runtime_error(path + ": cannot write the image");
}

cv::Mat readPng(const std::string& path) {
  std::FILE* f = std::fopen(path.c_str(), "rb");
  if (!f) return {};
  unsigned char sig[8];
  cv::Mat out;
  std::vector<png_bytep> rows;
  const bool png = std::fread(sig, 1, 8, f) == 8 && png_sig_cmp(sig, 0, 8) == 0;
  std::rewind(f);
  const bool read = png && decode(f, out, rows);
  std::fclose(f);
  return read ? out : cv::Mat();
}

}  // namespace telemetry
