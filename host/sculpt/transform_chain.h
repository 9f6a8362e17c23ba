// The transformation chain of the paper (docs/sculpting.md §1.2): clip = P V N M p, then the
// homogeneous divide to normalised device coordinates, then the viewport to window pixels.
// Double precision throughout, so that screen-space checks hold to far below a pixel.
#pragma once

#include <glm/glm.hpp>

namespace ballmouse::sculpt {

struct Viewport {
  int width = 1280;
  int height = 720;
};

enum class ProjectionKind { perspective, orthographic };

struct Projection {
  ProjectionKind kind = ProjectionKind::perspective;
  double vertical_fov = glm::radians(40.0);  // perspective, radians
  double half_height = 1.3;                  // orthographic: half the view height, eye units
  double near_plane = 0.01;
  double far_plane = 100.0;
};

struct TransformChain {
  glm::dmat4 model{1.0};  // M: model to node coordinates
  glm::dmat4 node{1.0};   // N: node to world; where 6-DOF motion accumulates; its translation
                          // is the centre of rotation
  glm::dmat4 view{1.0};   // V: world to eye, eye at the origin looking down -z
  Projection projection;
  Viewport viewport;

  glm::dmat4 projection_matrix() const;
  glm::dmat4 model_to_eye() const { return view * node * model; }
  glm::dmat4 model_to_clip() const { return projection_matrix() * model_to_eye(); }
};

/// The chain a new document starts with: M = N = identity, the camera 3.5 units back along +z
/// so that an object of radius 1 at the origin fills most of the view, turning about its centre.
TransformChain default_transform_chain(const Viewport& viewport);

/// A point in window pixels (origin at the top-left, y down) with its NDC depth and clip w.
struct WindowPoint {
  glm::dvec2 position;
  double depth;  // NDC z in [-1, 1] inside the view volume
  double w;      // clip w: positive in front of the eye
};

WindowPoint clip_to_window(const glm::dvec4& clip, const Viewport& viewport);

/// p (model coordinates) through P V N M, the divide and the viewport.
WindowPoint project_to_window(const glm::dmat4& model_to_clip, const Viewport& viewport,
                              const glm::dvec3& p);

/// Window pixels to NDC x and y.
glm::dvec2 window_to_ndc(const Viewport& viewport, const glm::dvec2& window);

/// The NDC translation of a mouse move of window_delta pixels (y down): (2 dx / DX, -2 dy / DY),
/// the Delta of the pinch and of moving the centre of rotation (docs/sculpting.md §1.6).
glm::dvec2 window_delta_to_ndc(const Viewport& viewport, const glm::dvec2& window_delta);

/// Applies a pure NDC translation to a clip-space point: (x + dx w, y + dy w, z, w), a shift of
/// (dx, dy) after the divide (docs/sculpting.md §1.6).
glm::dvec4 translate_clip(const glm::dvec4& clip, const glm::dvec2& ndc_delta);

}  // namespace ballmouse::sculpt
