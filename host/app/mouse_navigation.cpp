#include "host/app/mouse_navigation.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace ballmouse::app {
namespace {

constexpr double kRadiansPerPixel = 0.008;
constexpr double kZoomPerNotch = 0.1;  // of the distance to the centre of rotation

int16_t counts(double value) {
  const double limit = std::numeric_limits<int16_t>::max();
  return static_cast<int16_t>(std::lround(std::clamp(value, -limit, limit)));
}

// The height of the view, in the units the motion translates by (navigation_scale): the object
// then follows the cursor in a pan.
double view_height_per_scale(const sculpt::TransformChain& chain) {
  return 2.0 * std::tan(chain.projection.vertical_fov / 2.0);
}

}  // namespace

void MouseNavigation::press(sculpt::MouseButton button, sculpt::Tool tool,
                            const glm::dvec2& cursor) {
  if (drag_ != Drag::none) return;
  const bool navigate = tool == sculpt::Tool::navigate;
  if (button == sculpt::MouseButton::left && navigate)
    drag_ = Drag::orbit;
  else if (button == sculpt::MouseButton::middle ||
           (button == sculpt::MouseButton::right && navigate))
    drag_ = Drag::pan;
  else
    return;
  drag_button_ = button;
  last_ = cursor;
}

void MouseNavigation::release(sculpt::MouseButton button) {
  if (drag_ != Drag::none && button == drag_button_) drag_ = Drag::none;
}

std::optional<sculpt::MotionEvent> MouseNavigation::move(const glm::dvec2& cursor,
                                                         const sculpt::Session& session) {
  if (drag_ == Drag::none) return std::nullopt;
  const glm::dvec2 delta = cursor - last_;
  last_ = cursor;
  if (delta == glm::dvec2(0.0)) return std::nullopt;
  const sculpt::MotionSettings& settings = session.motion_settings();
  sculpt::MotionEvent motion;
  if (drag_ == Drag::orbit) {
    if (settings.rotation_gain <= 0.0) return std::nullopt;
    // Dragging right turns the front to the right (about +Y), dragging down turns it down
    // (about +X); the window's y grows downwards.
    motion.axes[3] = counts(delta.y * kRadiansPerPixel / settings.rotation_gain);
    motion.axes[4] = counts(delta.x * kRadiansPerPixel / settings.rotation_gain);
  } else {
    if (settings.translation_gain <= 0.0) return std::nullopt;
    const sculpt::TransformChain& chain = session.chain();
    const double per_pixel = view_height_per_scale(chain) / std::max(chain.viewport.height, 1) /
                             settings.translation_gain;
    motion.axes[0] = counts(delta.x * per_pixel);
    motion.axes[1] = counts(-delta.y * per_pixel);
  }
  return motion;
}

std::optional<sculpt::MotionEvent> MouseNavigation::scroll(double notches,
                                                           const sculpt::Session& session) {
  const double gain = session.motion_settings().translation_gain;
  if (notches == 0.0 || gain <= 0.0) return std::nullopt;
  sculpt::MotionEvent motion;
  // +Z points toward the user: the wheel turned away brings the object nearer.
  motion.axes[2] = counts(notches * kZoomPerNotch / gain);
  return motion;
}

}  // namespace ballmouse::app
