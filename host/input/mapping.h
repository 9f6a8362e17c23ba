// The input mapping shared by every source: what a user changes about the motion before a
// program sees it. Buttons and device events pass unchanged.
//
// Each motion event goes through these steps, in this order (defaults leave it as it is):
//   1. swap and sign: output axis i reads input axis axes[i].source, negated when axes[i].invert
//      (default: each axis reads itself, not inverted);
//   2. dead zone: a value within ±dead_zone becomes 0, and the rest is moved towards 0 by
//      dead_zone, so output starts from 0 at the edge (device units; default 0);
//   3. sensitivity: times sensitivity and times axes[i].sensitivity, rounded, held to int16
//      (defaults 1.0);
//   4. lock: "translation" zeroes tx, ty, tz; "rotation" zeroes rx, ry, rz (default "none");
//   5. dominant axis: only the axis of largest magnitude is kept, the lowest on a tie
//      (default off);
//   6. smoothing: out = smoothing * previous out + (1 - smoothing) * in, from 0 (off, the
//      default) to below 1; a motion event that is all zero after step 5 (the device at rest)
//      is passed as all zero and restarts the filter, so nothing drifts on after release.
#pragma once

#include <array>

#include "host/input/source.h"

namespace ballmouse::input {

enum class MotionLock { none, translation, rotation };

struct AxisMapping {
  int source = 0;  // input axis feeding this output axis: 0..5 = tx, ty, tz, rx, ry, rz
  bool invert = false;
  double sensitivity = 1.0;

  bool operator==(const AxisMapping&) const = default;
};

struct InputMapping {
  std::array<AxisMapping, kAxisCount> axes = {{{0, false, 1.0},
                                               {1, false, 1.0},
                                               {2, false, 1.0},
                                               {3, false, 1.0},
                                               {4, false, 1.0},
                                               {5, false, 1.0}}};
  double sensitivity = 1.0;
  int dead_zone = 0;
  MotionLock lock = MotionLock::none;
  bool dominant_axis = false;
  double smoothing = 0.0;

  bool operator==(const InputMapping&) const = default;
};

// Applies a mapping to a stream of events; holds the smoothing filter's state.
class InputMapper {
 public:
  explicit InputMapper(const InputMapping& mapping = {});

  // Maps a motion event in place; other events are left alone.
  void apply(InputEvent& event);
  const InputMapping& mapping() const { return mapping_; }

 private:
  InputMapping mapping_;
  std::array<double, kAxisCount> smoothed_{};
};

}  // namespace ballmouse::input
