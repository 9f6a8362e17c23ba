#include "host/app/render/framebuffer_image.h"

#include <epoxy/gl.h>
#include <stb_image_write.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <system_error>

namespace ballmouse::app {

Image read_framebuffer(int x, int y, int width, int height) {
  Image image;
  if (width <= 0 || height <= 0) return image;
  image.width = width;
  image.height = height;
  const size_t row_bytes = static_cast<size_t>(width) * 4;
  std::vector<uint8_t> bottom_up(row_bytes * static_cast<size_t>(height));
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadPixels(x, y, width, height, GL_RGBA, GL_UNSIGNED_BYTE, bottom_up.data());
  image.rgba.resize(bottom_up.size());
  for (int row = 0; row < height; ++row)
    std::memcpy(&image.rgba[static_cast<size_t>(row) * row_bytes],
                &bottom_up[static_cast<size_t>(height - 1 - row) * row_bytes], row_bytes);
  return image;
}

bool write_png(const std::filesystem::path& path, const Image& image, std::string& error) {
  if (image.width <= 0 || image.height <= 0 ||
      image.rgba.size() !=
          static_cast<size_t>(image.width) * static_cast<size_t>(image.height) * 4) {
    error = "no image to write to " + path.string();
    return false;
  }
  // A screenshot is opaque: the framebuffer's alpha may hold anything the last draw left.
  std::vector<uint8_t> rgb(static_cast<size_t>(image.width) * static_cast<size_t>(image.height) *
                           3);
  for (size_t pixel = 0; pixel < rgb.size() / 3; ++pixel)
    std::memcpy(&rgb[3 * pixel], &image.rgba[4 * pixel], 3);

  std::filesystem::path temporary = path;
  temporary += ".tmp-" + std::to_string(getpid());
  if (stbi_write_png(temporary.c_str(), image.width, image.height, 3, rgb.data(),
                     image.width * 3) == 0) {
    std::error_code ignored;
    std::filesystem::remove(temporary, ignored);
    error = "cannot write " + path.string() + ": " + std::strerror(errno);
    return false;
  }
  std::error_code failure;
  std::filesystem::rename(temporary, path, failure);
  if (failure) {
    std::error_code ignored;
    std::filesystem::remove(temporary, ignored);
    error = "cannot write " + path.string() + ": " + failure.message();
    return false;
  }
  return true;
}

}  // namespace ballmouse::app
