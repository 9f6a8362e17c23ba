// Scene in hand (sculpting.md 1.2, 5): a 6-DOF motion event turns and moves the object in eye
// coordinates about the current centre of rotation, applied to N.
#pragma once

#include <array>
#include <cstdint>

#include "host/sculpt/transform_chain.h"

namespace ballmouse::sculpt {

struct MotionSettings {
  // Translation per count, as a fraction of the navigation scale (navigation_scale): the object
  // moves as fast on screen whether it is near or far.
  double translation_gain = 1.0 / 4096.0;
  double rotation_gain = 1.0 / 4096.0;  // radians per count
  bool translation_locked = false;
  bool rotation_locked = false;
  bool dominant_axis = false;  // only the largest of the (unlocked) six axes acts
};

/// The length that one translation unit is scaled by: in perspective the distance from the eye
/// to the centre of rotation; in orthographic the distance at which the perspective view would
/// show the same height.
double navigation_scale(const TransformChain& chain);

/// N' = V^-1 T(t) T(c) R T(-c) V N, with c the centre of rotation in eye coordinates, R the
/// right-handed rotation by the vector (rx, ry, rz) * rotation_gain and t = (tx, ty, tz) *
/// translation_gain * navigation_scale.
///
/// @param[in] axes          canonical frame: +X right, +Y up, +Z toward the user
///                          (protocol/event.h), [tx, ty, tz, rx, ry, rz]
/// @param[in] settings      gains, locks and dominant-axis mode
/// @param[in,out] chain     N changes, nothing else
void apply_motion(const std::array<int16_t, 6>& axes, const MotionSettings& settings,
                  TransformChain& chain);

}  // namespace ballmouse::sculpt
