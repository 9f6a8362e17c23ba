// Screenshots: the pixels of the bound framebuffer, and PNG files of them.
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace ballmouse::app {

struct Image {
  int width = 0;
  int height = 0;
  std::vector<uint8_t> rgba;  // top row first, 4 bytes per pixel
};

/// Reads (x, y, width, height) of the bound read framebuffer (origin bottom-left, as GL has it)
/// into an image whose first row is the top row.
Image read_framebuffer(int x, int y, int width, int height);

/// Writes the image as PNG, atomically (a temporary file beside it, then a rename).
///
/// @param[out] error  why it failed
bool write_png(const std::filesystem::path& path, const Image& image, std::string& error);

}  // namespace ballmouse::app
