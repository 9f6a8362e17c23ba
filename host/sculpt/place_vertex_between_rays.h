// Vertex creation by two rays (paper 4.1, docs/sculpting.md §1.3 and §2): the new vertex is the
// midpoint of the closest points of the two cursor lines.
#pragma once

#include <glm/glm.hpp>

#include "host/sculpt/cursor_ray.h"

namespace ballmouse::sculpt {

/// Below this angle between the rays the placement is refused: depth is too uncertain.
inline constexpr double kMinimumRayAngle = glm::radians(2.0);

struct RayPairPlacement {
  bool placed = false;  // false: the rays are nearly parallel, turn the object further
  glm::dvec3 point{};   // (P(s) + Q(t)) / 2, model coordinates
  double angle = 0.0;   // radians between the two lines, acos(|b| / sqrt(a c))
  double gap = 0.0;     // |P(s) - Q(t)|: how far apart the two aims passed
  double s = 0.0;       // parameter on the first ray; negative: behind its eye
  double t = 0.0;       // parameter on the second ray
};

/// Closest points of the lines P(s) = p1 + s d1 and Q(t) = p2 + t d2 (docs/sculpting.md §2).
///
/// @param[in] first      ray 1, model coordinates
/// @param[in] second     ray 2, model coordinates
/// @param[in] min_angle  refuse below this angle (radians)
RayPairPlacement place_vertex_between_rays(const Ray& first, const Ray& second,
                                           double min_angle = kMinimumRayAngle);

}  // namespace ballmouse::sculpt
