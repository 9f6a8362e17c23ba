// The pinch (docs/sculpting.md §1.6): the apex of a deformation follows the mouse on screen at its
// own depth, whatever the object's distance and orientation.
#pragma once

#include <glm/glm.hpp>

#include "host/sculpt/transform_chain.h"

namespace ballmouse::sculpt {

/// t_a' = M^-1 N^-1 V^-1 P^-1 Delta P V N M t_a, with Delta the NDC translation of the mouse
/// move (no z change) applied in clip space and a single divide at the end.
///
/// @param[in] chain         the current P V N M
/// @param[in] apex          t_a, model coordinates
/// @param[in] window_delta  mouse motion in window pixels (y down)
/// @return t_a', model coordinates
glm::dvec3 pinch_apex(const TransformChain& chain, const glm::dvec3& apex,
                      const glm::dvec2& window_delta);

}  // namespace ballmouse::sculpt
