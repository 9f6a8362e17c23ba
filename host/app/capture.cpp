#include "host/app/capture.h"

#include <cstdio>
#include <glm/gtc/constants.hpp>

#include "host/app/render/framebuffer_image.h"

namespace ballmouse::app {
namespace {

// The turntable turns by this many counts per frame, with the gain set to match.
constexpr int16_t kCountsPerFrame = 1000;

}  // namespace

bool write_screenshot(SceneRenderer& renderer, const sculpt::Session& session,
                      const RenderSettings& settings, const WindowSize& size,
                      const std::filesystem::path& path, std::string& error) {
  renderer.draw(session, settings, 0, 0, size.width, size.height);
  return write_png(path, read_framebuffer(0, 0, size.width, size.height), error);
}

bool write_turntable(SceneRenderer& renderer, const sculpt::Session& session,
                     const RenderSettings& settings, const WindowSize& size,
                     const std::filesystem::path& folder, int frames, std::string& error) {
  std::error_code code;
  std::filesystem::create_directories(folder, code);
  if (code) {
    error = "cannot create '" + folder.string() + "': " + code.message();
    return false;
  }
  sculpt::Session turning = session;
  const double radians_per_frame = glm::two_pi<double>() / frames;
  turning.apply(
      {std::nullopt, sculpt::CommandEvent{"navigation",
                                          {{"rotation-gain", radians_per_frame / kCountsPerFrame},
                                           {"rotation-lock", false},
                                           {"dominant-axis", false}}}});
  sculpt::MotionEvent step;
  step.axes[4] = kCountsPerFrame;  // about the eye's +Y, the screen's vertical
  for (int frame = 0; frame < frames; ++frame) {
    char name[32];
    std::snprintf(name, sizeof name, "turntable_%04d.png", frame);
    if (!write_screenshot(renderer, turning, settings, size, folder / name, error)) return false;
    turning.apply({std::nullopt, step});
  }
  return true;
}

}  // namespace ballmouse::app
