#include "host/app/render/view_matrices.h"

#include <glm/gtc/matrix_transform.hpp>

namespace ballmouse::app {
namespace {

constexpr double kDefaultCameraDistance = 3.5;  // default_transform_chain()'s

}  // namespace

ViewMatrices centre_view(const sculpt::TransformChain& chain) {
  return {chain.model_to_eye(), chain.projection_matrix()};
}

double convergence_distance(const sculpt::TransformChain& chain) {
  const glm::dvec4 centre = chain.view * chain.node * glm::dvec4(0.0, 0.0, 0.0, 1.0);
  const double depth = -centre.z;
  return depth > chain.projection.near_plane ? depth : kDefaultCameraDistance;
}

ViewMatrices eye_view(const sculpt::TransformChain& chain, Eye eye, double separation,
                      const sculpt::Viewport& region) {
  sculpt::TransformChain eye_chain = chain;
  eye_chain.viewport = region;
  const double eye_x = (eye == Eye::left ? -0.5 : 0.5) * separation;
  const glm::dmat4 to_eye = glm::translate(glm::dmat4(1.0), glm::dvec3(-eye_x, 0.0, 0.0));
  const glm::dmat4 projection = eye_chain.projection_matrix();

  // Where the centre view's point on the axis at the convergence depth lands in this eye; the
  // frustum shift (a constant NDC translation, x + dx w in clip space) brings it back to the
  // middle.
  const glm::dvec4 on_axis =
      projection * glm::dvec4(-eye_x, 0.0, -convergence_distance(chain), 1.0);
  glm::dmat4 shift(1.0);
  shift[3][0] = -on_axis.x / on_axis.w;
  return {to_eye * chain.model_to_eye(), shift * projection};
}

}  // namespace ballmouse::app
