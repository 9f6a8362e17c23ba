// Picking: the face, edge and vertex under the cursor, nearest the eye, through the model-space
// triangle tree (valid while only N changes, so a pick on a million vertices stays interactive).
#pragma once

#include <cstdint>
#include <glm/glm.hpp>
#include <optional>

#include "host/sculpt/adjacency.h"
#include "host/sculpt/mesh.h"
#include "host/sculpt/spatial_index.h"
#include "host/sculpt/transform_chain.h"

namespace ballmouse::sculpt {

struct Pick {
  // The nearest face the cursor ray hits inside the view volume, and where (model coordinates).
  std::optional<uint32_t> face;
  glm::dvec3 point{0.0};
  double s = 0.0;  // on cursor_ray(): 0 near plane, 1 far plane
  // Of that face, the corner and the side nearest the cursor on screen. With no face under the
  // cursor, the visible vertex nearest the cursor within vertex_radius pixels (vertices without
  // faces are found this way), and no edge.
  std::optional<uint32_t> vertex;
  std::optional<uint32_t> edge;  // as in the halfedge mesh
};

/// @param[in] cursor         window pixels
/// @param[in] vertex_radius  pixels; how far from the cursor a vertex may be when no face is hit
Pick pick(const Mesh& mesh, const MeshAdjacency& adjacency, const SpatialIndex& index,
          const TransformChain& chain, const glm::dvec2& cursor, double vertex_radius);

}  // namespace ballmouse::sculpt
