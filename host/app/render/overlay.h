// The markers drawn over the mesh: the apex of a running deformation and how far it has been
// pulled, the create tool's reference line, and the centre of rotation. All in model
// coordinates, so they go through the same P V N M as the mesh.
#pragma once

#include <glm/glm.hpp>
#include <vector>

#include "host/app/render/scene_renderer.h"

namespace ballmouse::app {

struct OverlayVertex {
  glm::vec3 position;
  glm::vec3 colour;
  float size;  // points: diameter in pixels
};

struct Overlay {
  std::vector<OverlayVertex> lines;  // pairs
  std::vector<OverlayVertex> points;
};

inline constexpr glm::vec3 kApexColour{0.95f, 0.20f, 0.60f};
inline constexpr glm::vec3 kReferenceLineColour{1.0f, 0.85f, 0.15f};
inline constexpr glm::vec3 kPivotColour{0.25f, 0.90f, 1.0f};

Overlay build_overlay(const sculpt::Session& session, const RenderSettings& settings);

}  // namespace ballmouse::app
