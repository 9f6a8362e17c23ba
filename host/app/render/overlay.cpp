#include "host/app/render/overlay.h"

namespace ballmouse::app {
namespace {

constexpr float kApexSize = 11.0f;
constexpr float kPivotSize = 9.0f;
constexpr double kPivotArm = 0.12;  // world units: half the length of each arm of its cross

glm::vec3 as_vec3(const sculpt::Point& p) {
  return {p[0], p[1], p[2]};
}

void add_line(Overlay& overlay, const glm::dvec3& from, const glm::dvec3& to,
              const glm::vec3& colour) {
  overlay.lines.push_back({glm::vec3(from), colour, 1.0f});
  overlay.lines.push_back({glm::vec3(to), colour, 1.0f});
}

}  // namespace

Overlay build_overlay(const sculpt::Session& session, const RenderSettings& settings) {
  Overlay overlay;
  // The reference line from the near to the far plane of the view it was made in.
  if (const auto& ray = session.first_ray())
    add_line(overlay, ray->at(0.0), ray->at(1.0), kReferenceLineColour);

  if (const sculpt::Deformation* deformation = session.deformation();
      deformation && settings.show_deformation) {
    const glm::vec3 apex = as_vec3(session.mesh().points()[deformation->apex]);
    add_line(overlay, deformation->apex_rest, glm::dvec3(apex), kApexColour);
    overlay.points.push_back({apex, kApexColour, kApexSize});
  }

  if (settings.show_pivot) {
    const sculpt::TransformChain& chain = session.chain();
    const glm::dmat4 world_to_model = glm::inverse(chain.node * chain.model);
    const glm::dvec3 pivot(chain.node[3]);
    auto in_model = [&](const glm::dvec3& world) {
      return glm::dvec3(world_to_model * glm::dvec4(world, 1.0));
    };
    for (int axis = 0; axis < 3; ++axis) {
      glm::dvec3 arm(0.0);
      arm[axis] = kPivotArm;
      add_line(overlay, in_model(pivot - arm), in_model(pivot + arm), kPivotColour);
    }
    overlay.points.push_back({glm::vec3(in_model(pivot)), kPivotColour, kPivotSize});
  }
  return overlay;
}

}  // namespace ballmouse::app
