// Scene in hand (docs/sculpting.md §1.2, §4): a 6-DOF motion turns and moves the object in eye
// coordinates about the current centre of rotation, applied to N. A device's values are
// velocities (apply_motion_for: value × time); a step (apply_motion: the mouse's navigation and
// session logs from before the device's values were rates) moves by the values once.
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

// Held for one second, a device's values move the object as far as this many steps of the same
// values: the gains stay per count of one step, and a push of 60 counts turns about 42° a second
// (60 × 50 / 4096 radians).
constexpr double kStepsPerSecond = 50.0;

/// As apply_motion with the values held as velocities for `seconds`: the axes scaled by
/// seconds × kStepsPerSecond. Negative seconds move back (a correction of time already applied).
/// A turn adds up exactly however its time is cut into frames; a translation's length follows
/// the distance to the eye (navigation_scale), which it changes, so there the cuts agree to first
/// order.
void apply_motion_for(const std::array<int16_t, 6>& axes, double seconds,
                      const MotionSettings& settings, TransformChain& chain);

}  // namespace ballmouse::sculpt
