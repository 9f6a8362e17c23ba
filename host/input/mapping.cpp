#include "mapping.h"

#include <algorithm>
#include <cmath>

namespace ballmouse::input {

namespace {

constexpr int kTranslationAxes = 3;

double to_int16_range(double value) {
  return std::clamp(std::round(value), -32768.0, 32767.0);
}

}  // namespace

InputMapper::InputMapper(const InputMapping& mapping) : mapping_(mapping) {}

void InputMapper::apply(InputEvent& event) {
  if (event.kind != InputEvent::Kind::motion) return;

  std::array<double, kAxisCount> values{};
  for (int i = 0; i < kAxisCount; ++i) {
    const AxisMapping& axis = mapping_.axes[i];
    double value = axis.source >= 0 && axis.source < kAxisCount ? event.axes[axis.source] : 0;
    if (axis.invert) value = -value;
    const double dead_zone = mapping_.dead_zone;
    value = std::abs(value) <= dead_zone ? 0.0 : value - std::copysign(dead_zone, value);
    values[i] = to_int16_range(value * mapping_.sensitivity * axis.sensitivity);
  }

  if (mapping_.lock != MotionLock::none) {
    const int first = mapping_.lock == MotionLock::translation ? 0 : kTranslationAxes;
    std::fill(values.begin() + first, values.begin() + first + kTranslationAxes, 0.0);
  }

  if (mapping_.dominant_axis) {
    const auto largest = std::max_element(
        values.begin(), values.end(), [](double a, double b) { return std::abs(a) < std::abs(b); });
    const double kept = *largest;
    const auto index = largest - values.begin();
    values.fill(0.0);
    values[index] = kept;
  }

  const bool at_rest = std::all_of(values.begin(), values.end(), [](double v) { return v == 0; });
  if (at_rest) smoothed_.fill(0.0);
  for (int i = 0; i < kAxisCount; ++i) {
    if (!at_rest && mapping_.smoothing > 0) {
      smoothed_[i] = mapping_.smoothing * smoothed_[i] + (1 - mapping_.smoothing) * values[i];
      values[i] = to_int16_range(smoothed_[i]);
    }
    event.axes[i] = static_cast<std::int16_t>(values[i]);
  }
}

}  // namespace ballmouse::input
