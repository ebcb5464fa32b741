#pragma once
// An 8-bit RGB image, rows top to bottom, and its PNG file.

#include <cstdint>
#include <string>
#include <vector>

namespace safeite::render {

struct Image {
  int width = 0;
  int height = 0;
  std::vector<std::uint8_t> rgb;  // width * height * 3

  Image() = default;
  Image(int w, int h)
      : width(w), height(h), rgb(static_cast<std::size_t>(w) * static_cast<std::size_t>(h) * 3, 0) {}
  std::uint8_t* pixel(int x, int y) { return &rgb[(static_cast<std::size_t>(y) * width + x) * 3]; }
  const std::uint8_t* pixel(int x, int y) const {
    return &rgb[(static_cast<std::size_t>(y) * width + x) * 3];
  }
  // Copies `other` with its top-left corner at (x, y); the parts outside are cut.
  void paste(const Image& other, int x, int y);
};

// Encodes `image` as PNG (no time stamp: the same image gives the same bytes) and writes it
// atomically. Throws IoError naming the path.
void write_png(const std::string& path, const Image& image);
// Reads an 8-bit PNG as RGB (tests and tools); IoError naming the path.
Image read_png(const std::string& path);
// The PNG bytes of `image`.
std::string encode_png(const Image& image);

}  // namespace safeite::render
