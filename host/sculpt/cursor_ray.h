// The line a 2D cursor fixes in space (docs/sculpting.md §1.3), in model coordinates so that it
// stays comparable while the object moves.
#pragma once

#include <glm/glm.hpp>

#include "host/sculpt/transform_chain.h"

namespace ballmouse::sculpt {

/// origin + s direction: s = 0 on the near plane, s = 1 on the far plane.
struct Ray {
  glm::dvec3 origin;
  glm::dvec3 direction;

  glm::dvec3 at(double s) const { return origin + s * direction; }
};

/// The cursor's ray: the window point unprojected at NDC z = -1 and z = +1 with (P V N M)^-1,
/// each divided by its w.
///
/// @param[in] chain   the current transformation chain
/// @param[in] cursor  window pixels, origin at the top-left
/// @return the ray in model coordinates
Ray cursor_ray(const TransformChain& chain, const glm::dvec2& cursor);

/// The same from an inverse of P V N M that the caller already has.
Ray cursor_ray(const glm::dmat4& clip_to_model, const Viewport& viewport, const glm::dvec2& cursor);

}  // namespace ballmouse::sculpt
