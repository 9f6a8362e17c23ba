// The acceleration structure of picking and sweep selection: one BVH over the fan triangles of
// the faces, for rays and face/edge queries, and one over the vertices.
#pragma once

#include <cstdint>
#include <vector>

#include "host/sculpt/adjacency.h"
#include "host/sculpt/bvh.h"
#include "host/sculpt/mesh.h"

namespace ballmouse::sculpt {

// Triangle k of a face is (v_0, v_k, v_k+1), from the face's first vertex.
struct IndexedTriangle {
  uint32_t face;
  uint32_t a, b, c;
};

struct SpatialIndex {
  std::vector<IndexedTriangle> triangles;
  Bvh triangle_tree;  // items: indices into triangles
  Bvh vertex_tree;    // items: vertex indices
};

/// Builds both trees; valid until the topology changes.
void build_spatial_index(const Mesh& mesh, const MeshAdjacency& adjacency, SpatialIndex& index);

/// After vertices moved: the same trees with bounds recomputed from the current positions.
void refit_spatial_index(const Mesh& mesh, SpatialIndex& index);

}  // namespace ballmouse::sculpt
