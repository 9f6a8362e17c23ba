#include "host/sculpt/place_vertex_between_rays.h"

#include <algorithm>
#include <cmath>

namespace ballmouse::sculpt {

RayPairPlacement place_vertex_between_rays(const Ray& first, const Ray& second, double min_angle) {
  const glm::dvec3 w = first.origin - second.origin;
  const double a = glm::dot(first.direction, first.direction);
  const double b = glm::dot(first.direction, second.direction);
  const double c = glm::dot(second.direction, second.direction);
  const double d = glm::dot(first.direction, w);
  const double e = glm::dot(second.direction, w);
  const double denominator = a * c - b * b;

  RayPairPlacement placement;
  if (a <= 0.0 || c <= 0.0) return placement;
  placement.angle = std::acos(std::min(1.0, std::fabs(b) / std::sqrt(a * c)));
  // D / (a c) is sin^2 of the angle between the lines.
  const double sine_squared = denominator / (a * c);
  if (!(sine_squared > 0.0) || placement.angle < min_angle) return placement;

  placement.s = (b * e - c * d) / denominator;
  placement.t = (a * e - b * d) / denominator;
  const glm::dvec3 on_first = first.at(placement.s);
  const glm::dvec3 on_second = second.at(placement.t);
  placement.point = (on_first + on_second) / 2.0;
  placement.gap = glm::length(on_first - on_second);
  placement.placed = true;
  return placement;
}

}  // namespace ballmouse::sculpt
