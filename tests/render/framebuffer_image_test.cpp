// Screenshots: the framebuffer read top row first, written as PNG atomically.
#include "host/app/render/framebuffer_image.h"

#include <gtest/gtest.h>
#include <stb_image.h>
#include <unistd.h>

#include <filesystem>

#include "tests/render/render_test_support.h"

namespace ballmouse::app {
namespace {

using testing::kHeight;
using testing::kWidth;
using testing::RenderTest;

std::filesystem::path scratch_directory() {
  const std::filesystem::path directory = std::filesystem::temp_directory_path() /
                                          ("ballmouse-render-test-" + std::to_string(getpid()));
  std::filesystem::create_directories(directory);
  return directory;
}

TEST_F(RenderTest, ReadsTheTopRowFirst) {
  glEnable(GL_SCISSOR_TEST);
  glClearColor(0.0f, 0.0f, 1.0f, 1.0f);
  glScissor(0, 0, kWidth, kHeight);
  glClear(GL_COLOR_BUFFER_BIT);
  glClearColor(1.0f, 0.0f, 0.0f, 1.0f);
  glScissor(0, kHeight - 10, kWidth, 10);  // GL's top ten rows
  glClear(GL_COLOR_BUFFER_BIT);
  glDisable(GL_SCISSOR_TEST);
  const Image image = read_framebuffer(0, 0, kWidth, kHeight);
  ASSERT_EQ(image.width, kWidth);
  ASSERT_EQ(image.height, kHeight);
  EXPECT_EQ(testing::pixel(image, 5, 0).r, 255);
  EXPECT_EQ(testing::pixel(image, 5, 9).r, 255);
  EXPECT_EQ(testing::pixel(image, 5, 10).b, 255);
  EXPECT_EQ(testing::pixel(image, 5, kHeight - 1).b, 255);
}

TEST(WritePng, WritesTheImageAndLeavesNoTemporaryFile) {
  const std::filesystem::path directory = scratch_directory();
  Image image{3, 2, {}};
  for (int i = 0; i < 6; ++i)
    image.rgba.insert(image.rgba.end(), {uint8_t(40 * i), uint8_t(255 - i), 7, 255});
  std::string error;
  const std::filesystem::path path = directory / "shot.png";
  ASSERT_TRUE(write_png(path, image, error)) << error;
  int width = 0;
  int height = 0;
  int channels = 0;
  unsigned char* pixels = stbi_load(path.c_str(), &width, &height, &channels, 4);
  ASSERT_NE(pixels, nullptr);
  EXPECT_EQ(width, 3);
  EXPECT_EQ(height, 2);
  EXPECT_EQ(std::vector<uint8_t>(pixels, pixels + 24), image.rgba);
  stbi_image_free(pixels);
  size_t files = 0;
  for ([[maybe_unused]] const auto& entry : std::filesystem::directory_iterator(directory))
    ++files;
  EXPECT_EQ(files, 1u);
  std::filesystem::remove_all(directory);
}

TEST(WritePng, SaysWhyItFailed) {
  const std::filesystem::path directory = scratch_directory();
  std::string error;
  const Image image{1, 1, {1, 2, 3, 255}};
  EXPECT_FALSE(write_png(directory / "missing" / "shot.png", image, error));
  EXPECT_NE(error.find("missing/shot.png"), std::string::npos) << error;
  EXPECT_FALSE(write_png(directory / "empty.png", Image{}, error));
  EXPECT_NE(error.find("no image"), std::string::npos) << error;
  EXPECT_FALSE(std::filesystem::exists(directory / "empty.png"));
  std::filesystem::remove_all(directory);
}

}  // namespace
}  // namespace ballmouse::app
