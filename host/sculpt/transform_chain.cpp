#include "host/sculpt/transform_chain.h"

#include <glm/gtc/matrix_transform.hpp>

namespace ballmouse::sculpt {

glm::dmat4 TransformChain::projection_matrix() const {
  const double aspect = static_cast<double>(viewport.width) / static_cast<double>(viewport.height);
  if (projection.kind == ProjectionKind::orthographic) {
    const double half_width = projection.half_height * aspect;
    return glm::ortho(-half_width, half_width, -projection.half_height, projection.half_height,
                      projection.near_plane, projection.far_plane);
  }
  return glm::perspective(projection.vertical_fov, aspect, projection.near_plane,
                          projection.far_plane);
}

TransformChain default_transform_chain(const Viewport& viewport) {
  TransformChain chain;
  chain.viewport = viewport;
  chain.view = glm::translate(glm::dmat4(1.0), glm::dvec3(0.0, 0.0, -3.5));
  return chain;
}

WindowPoint clip_to_window(const glm::dvec4& clip, const Viewport& viewport) {
  const glm::dvec3 ndc = glm::dvec3(clip) / clip.w;
  return {
      {(ndc.x + 1.0) * 0.5 * viewport.width, (1.0 - ndc.y) * 0.5 * viewport.height}, ndc.z, clip.w};
}

WindowPoint project_to_window(const glm::dmat4& model_to_clip, const Viewport& viewport,
                              const glm::dvec3& p) {
  return clip_to_window(model_to_clip * glm::dvec4(p, 1.0), viewport);
}

glm::dvec2 window_to_ndc(const Viewport& viewport, const glm::dvec2& window) {
  return {2.0 * window.x / viewport.width - 1.0, 1.0 - 2.0 * window.y / viewport.height};
}

glm::dvec2 window_delta_to_ndc(const Viewport& viewport, const glm::dvec2& window_delta) {
  return {2.0 * window_delta.x / viewport.width, -2.0 * window_delta.y / viewport.height};
}

glm::dvec4 translate_clip(const glm::dvec4& clip, const glm::dvec2& ndc_delta) {
  return {clip.x + ndc_delta.x * clip.w, clip.y + ndc_delta.y * clip.w, clip.z, clip.w};
}

}  // namespace ballmouse::sculpt
