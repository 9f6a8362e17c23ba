// The matrices one view is drawn with, from the session's transformation chain: the centre
// view itself, or one eye of a stereo pair.
//
// Stereo uses an asymmetric (off-axis) frustum, not toe-in: each eye sits half the separation
// along eye x, looking straight ahead, and its frustum is shifted sideways so that the plane
// through the centre of rotation has zero parallax. Nothing then has vertical parallax, and the
// object, which turns about that centre, stays near the screen plane. In an orthographic
// projection the shift cancels the eye's offset, so both eyes see the same image.
#pragma once

#include <glm/glm.hpp>

#include "host/sculpt/transform_chain.h"

namespace ballmouse::app {

struct ViewMatrices {
  glm::dmat4 model_to_eye{1.0};
  glm::dmat4 eye_to_clip{1.0};

  glm::dmat4 model_to_clip() const { return eye_to_clip * model_to_eye; }
};

enum class Eye { left, right };

/// P and V N M exactly as the chain has them, so that drawing lines up with picking.
ViewMatrices centre_view(const sculpt::TransformChain& chain);

/// One eye's matrices for a view region of the given size in pixels (the projection takes
/// that region's aspect ratio; the vertical field of view stays the chain's).
///
/// @param[in] separation  distance between the eyes, eye units
ViewMatrices eye_view(const sculpt::TransformChain& chain, Eye eye, double separation,
                      const sculpt::Viewport& region);

/// The eye-space depth at which the two eyes' images coincide: that of the centre of rotation,
/// or the default camera distance when the centre is not in front of the eye.
double convergence_distance(const sculpt::TransformChain& chain);

}  // namespace ballmouse::app
