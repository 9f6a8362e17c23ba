// Moving the centre of rotation (paper section 5, docs/sculpting.md §1.7): the node origin moves,
// the modelling matrix compensates (M' = N'^-1 N M), and so nothing moves on screen; only the
// point the ball turns the object about has moved.
#pragma once

#include <glm/glm.hpp>

#include "host/sculpt/transform_chain.h"

namespace ballmouse::sculpt {

/// The mouse moves the centre in screen space at its own depth:
/// o' = V^-1 P^-1 Delta P V o, with the divide once at the end.
///
/// @param[in] window_delta  mouse motion in window pixels (y down)
/// @param[in,out] chain     N's translation and M change; N M does not
void move_pivot(const glm::dvec2& window_delta, TransformChain& chain);

/// Centre on a point, e.g. the picked surface point.
///
/// @param[in] world_point   the new centre, in world coordinates (N M p for a model point p)
/// @param[in,out] chain     N's translation and M change; N M does not
void set_pivot(const glm::dvec3& world_point, TransformChain& chain);

}  // namespace ballmouse::sculpt
