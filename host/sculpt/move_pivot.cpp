#include "host/sculpt/move_pivot.h"

namespace ballmouse::sculpt {

void move_pivot(const glm::dvec2& window_delta, TransformChain& chain) {
  const glm::dmat4 world_to_clip = chain.projection_matrix() * chain.view;
  const glm::dvec4 clip = world_to_clip * chain.node[3];
  const glm::dvec4 moved = glm::inverse(world_to_clip) *
                           translate_clip(clip, window_delta_to_ndc(chain.viewport, window_delta));
  set_pivot(glm::dvec3(moved) / moved.w, chain);
}

void set_pivot(const glm::dvec3& world_point, TransformChain& chain) {
  glm::dmat4 node = chain.node;
  node[3] = glm::dvec4(world_point, 1.0);
  chain.model = glm::inverse(node) * chain.node * chain.model;
  chain.node = node;
}

}  // namespace ballmouse::sculpt
