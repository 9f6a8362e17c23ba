#include "host/sculpt/falloff.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace ballmouse::sculpt {
namespace {

double unclamped_weight(Falloff falloff, double r) {
  constexpr double pi = std::numbers::pi;
  const double u = 1.0 - r;  // Blender's curves are written in u (docs/sculpting.md §3.1)
  switch (falloff) {
    case Falloff::bell: {
      // Wyvill's soft-object curve: 1 - 22/9 r^2 + 17/9 r^4 - 4/9 r^6.
      const double r2 = r * r;
      return 1.0 + r2 * (-22.0 / 9.0 + r2 * (17.0 / 9.0 - r2 * (4.0 / 9.0)));
    }
    case Falloff::cusp:
      return u * u;
    case Falloff::single:
      return (1.0 + std::cos(pi * r)) / 2.0;
    case Falloff::box:
      return 1.0;
    case Falloff::sine:
      return (1.0 + std::cos(3.0 * pi * r)) / 2.0;
    case Falloff::wave:
      return u * (1.0 + std::cos(3.0 * pi * r)) / 2.0;
    case Falloff::alps:
      return u * (1.0 - std::fabs(std::sin(5.0 * pi * r / 2.0)));
    case Falloff::smooth:
      return u * u * (3.0 - 2.0 * u);
    case Falloff::sphere:
      return std::sqrt(std::max(0.0, 2.0 * u - u * u));
    case Falloff::root:
      return std::sqrt(std::max(0.0, u));
    case Falloff::inverse_square:
      return u * (2.0 - u);
    case Falloff::sharp:
      return u * u;
    case Falloff::linear:
      return u;
    case Falloff::constant:
      return 1.0;
  }
  return 1.0;
}

struct NamedFalloff {
  Falloff falloff;
  std::string_view name;
};

constexpr std::array<NamedFalloff, 14> kNames = {{
    {Falloff::bell, "bell"},
    {Falloff::cusp, "cusp"},
    {Falloff::single, "single"},
    {Falloff::box, "box"},
    {Falloff::sine, "sine"},
    {Falloff::wave, "wave"},
    {Falloff::alps, "alps"},
    {Falloff::smooth, "smooth"},
    {Falloff::sphere, "sphere"},
    {Falloff::root, "root"},
    {Falloff::inverse_square, "inverse-square"},
    {Falloff::sharp, "sharp"},
    {Falloff::linear, "linear"},
    {Falloff::constant, "constant"},
}};

}  // namespace

double falloff_weight(Falloff falloff, double r) {
  return std::clamp(unclamped_weight(falloff, std::clamp(r, 0.0, 1.0)), 0.0, 1.0);
}

std::string_view falloff_name(Falloff falloff) {
  for (const auto& entry : kNames)
    if (entry.falloff == falloff) return entry.name;
  return "bell";
}

std::optional<Falloff> falloff_from_name(std::string_view name) {
  for (const auto& entry : kNames)
    if (entry.name == name) return entry.falloff;
  return std::nullopt;
}

}  // namespace ballmouse::sculpt
