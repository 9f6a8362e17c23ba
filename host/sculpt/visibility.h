// What the user can see: an element is visible when it faces the viewer and the line of sight
// from the near plane to it is not blocked by another face (docs/sculpting.md §6: a ray cast
// through the same tree). Sweep selection's "visible only" mode and picking use these tests.
#pragma once

#include <cstddef>
#include <cstdint>
#include <glm/glm.hpp>

#include "host/sculpt/adjacency.h"
#include "host/sculpt/mesh.h"
#include "host/sculpt/spatial_index.h"
#include "host/sculpt/transform_chain.h"

namespace ballmouse::sculpt {

// One view's matrices, computed once per query.
struct ViewFrame {
  glm::dmat4 model_to_clip{1.0};
  glm::dmat4 clip_to_model{1.0};
  Viewport viewport;
  // The eye in model coordinates; w = 0 in orthographic views, where it is the direction
  // toward the viewer.
  glm::dvec4 eye{0.0};
};

ViewFrame view_frame(const TransformChain& chain);

/// Whether a surface at point with the given (area) normal turns toward the viewer.
bool facing_viewer(const ViewFrame& frame, const glm::dvec3& point, const glm::dvec3& normal);

/// Whether point is in front of the eye and no face outside ignored lies on the line of sight
/// between the near plane and point (faces within a millionth of the line's length of point do
/// not count).
bool in_sight(const Point* points, const SpatialIndex& index, const ViewFrame& frame,
              const glm::dvec3& point, const uint32_t* ignored, size_t ignored_count);

/// A vertex is visible when one of its faces faces the viewer (or it has none) and it is in
/// sight past its own faces.
bool vertex_visible(const Mesh& mesh, const MeshAdjacency& adjacency, const SpatialIndex& index,
                    const ViewFrame& frame, uint32_t vertex);

/// An edge is visible when one of its faces faces the viewer and its midpoint is in sight past
/// its own faces.
bool edge_visible(const Mesh& mesh, const MeshAdjacency& adjacency, const SpatialIndex& index,
                  const ViewFrame& frame, uint32_t edge);

/// A face is visible when it faces the viewer and its centroid is in sight past itself.
bool face_visible(const Mesh& mesh, const MeshAdjacency& adjacency, const SpatialIndex& index,
                  const ViewFrame& frame, uint32_t face);

}  // namespace ballmouse::sculpt
