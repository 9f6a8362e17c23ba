// The decay functions f(r) of a local deformation, exactly as docs/sculpting.md §3.1 defines
// them: the paper's seven (bell, cusp, single, box, sine, wave, alps) and Blender's
// proportional-editing curves under their Blender names.
#pragma once

#include <array>
#include <optional>
#include <string_view>

namespace ballmouse::sculpt {

enum class Falloff {
  bell,
  cusp,
  single,
  box,
  sine,
  wave,
  alps,
  smooth,
  sphere,
  root,
  inverse_square,
  sharp,
  linear,
  constant,
};

inline constexpr std::array<Falloff, 14> kFalloffs = {
    Falloff::bell,           Falloff::cusp,  Falloff::single, Falloff::box,      Falloff::sine,
    Falloff::wave,           Falloff::alps,  Falloff::smooth, Falloff::sphere,   Falloff::root,
    Falloff::inverse_square, Falloff::sharp, Falloff::linear, Falloff::constant,
};

/// f(r) in double precision: r is clamped to [0, 1] first and the result to [0, 1] after, so
/// rounding never leaves the range (docs/sculpting.md §3.2). f(0) = 1 for every function.
double falloff_weight(Falloff falloff, double r);

/// The name used by the session log and the UI: "bell", ..., "inverse-square", ...
std::string_view falloff_name(Falloff falloff);

/// The falloff with that name, if there is one.
std::optional<Falloff> falloff_from_name(std::string_view name);

}  // namespace ballmouse::sculpt
