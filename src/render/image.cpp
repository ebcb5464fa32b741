#include "safeite/render/image.hpp"

#include <png.h>

#include <algorithm>
#include <cstring>

#include "safeite/core/error.hpp"
#include "safeite/core/io.hpp"

namespace safeite::render {

void Image::paste(const Image& other, int x, int y) {
  const int x0 = std::max(0, x), x1 = std::min(width, x + other.width);
  if (x1 <= x0) return;
  for (int row = std::max(0, y); row < std::min(height, y + other.height); ++row) {
    std::memcpy(pixel(x0, row), other.pixel(x0 - x, row - y), static_cast<std::size_t>(x1 - x0) * 3);
  }
}

namespace {

void append_bytes(png_structp png, png_bytep data, png_size_t length) {
  static_cast<std::string*>(png_get_io_ptr(png))->append(reinterpret_cast<const char*>(data), length);
}

}  // namespace

std::string encode_png(const Image& image) {
  if (image.width <= 0 || image.height <= 0 ||
      image.rgb.size() != static_cast<std::size_t>(image.width) * image.height * 3)
    throw InvalidArgument("encode_png: the image has no pixels or the wrong size");
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
  png_infop info = png != nullptr ? png_create_info_struct(png) : nullptr;
  if (info == nullptr) {
    png_destroy_write_struct(&png, nullptr);
    throw IoError("libpng: out of memory");
  }
  std::string bytes;
  if (setjmp(png_jmpbuf(png))) {
    png_destroy_write_struct(&png, &info);
    throw IoError("libpng: cannot encode the image");
  }
  png_set_write_fn(png, &bytes, append_bytes, nullptr);
  png_set_IHDR(png, info, static_cast<png_uint_32>(image.width), static_cast<png_uint_32>(image.height), 8,
               PNG_COLOR_TYPE_RGB, PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
  png_write_info(png, info);
  for (int y = 0; y < image.height; ++y) png_write_row(png, const_cast<png_bytep>(image.pixel(0, y)));
  png_write_end(png, nullptr);
  png_destroy_write_struct(&png, &info);
  return bytes;
}

Image read_png(const std::string& path) {
  png_image png{};
  png.version = PNG_IMAGE_VERSION;
  if (png_image_begin_read_from_file(&png, path.c_str()) == 0)
    throw IoError(path + ": not a readable PNG (" + png.message + ")");
  png.format = PNG_FORMAT_RGB;
  Image image(static_cast<int>(png.width), static_cast<int>(png.height));
  if (png_image_finish_read(&png, nullptr, image.rgb.data(), 0, nullptr) == 0) {
    png_image_free(&png);
    throw IoError(path + ": corrupt PNG (" + png.message + ")");
  }
  return image;
}

void write_png(const std::string& path, const Image& image) {
  io::atomic_write_file(path, encode_png(image));
}

}  // namespace safeite::render
