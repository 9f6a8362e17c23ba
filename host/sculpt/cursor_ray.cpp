#include "host/sculpt/cursor_ray.h"

namespace ballmouse::sculpt {

Ray cursor_ray(const glm::dmat4& clip_to_model, const Viewport& viewport,
               const glm::dvec2& cursor) {
  const glm::dvec2 ndc = window_to_ndc(viewport, cursor);
  const glm::dvec4 near_point = clip_to_model * glm::dvec4(ndc, -1.0, 1.0);
  const glm::dvec4 far_point = clip_to_model * glm::dvec4(ndc, 1.0, 1.0);
  const glm::dvec3 origin = glm::dvec3(near_point) / near_point.w;
  return {origin, glm::dvec3(far_point) / far_point.w - origin};
}

Ray cursor_ray(const TransformChain& chain, const glm::dvec2& cursor) {
  return cursor_ray(glm::inverse(chain.model_to_clip()), chain.viewport, cursor);
}

}  // namespace ballmouse::sculpt
