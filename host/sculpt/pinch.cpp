#include "host/sculpt/pinch.h"

namespace ballmouse::sculpt {

glm::dvec3 pinch_apex(const TransformChain& chain, const glm::dvec3& apex,
                      const glm::dvec2& window_delta) {
  const glm::dmat4 model_to_clip = chain.model_to_clip();
  const glm::dvec4 clip = model_to_clip * glm::dvec4(apex, 1.0);
  const glm::dvec4 moved = glm::inverse(model_to_clip) *
                           translate_clip(clip, window_delta_to_ndc(chain.viewport, window_delta));
  return glm::dvec3(moved) / moved.w;
}

}  // namespace ballmouse::sculpt
