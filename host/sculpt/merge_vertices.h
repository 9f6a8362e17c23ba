// Merge: the given vertices become one, at their centroid, numbered as the lowest of them.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "host/sculpt/adjacency.h"
#include "host/sculpt/mesh.h"
#include "host/sculpt/mesh_diff.h"

namespace ballmouse::sculpt {

/// Faces that used several of them keep the merged vertex once; a face left with fewer than
/// three corners is removed; a face that would pass through the merged vertex twice refuses the
/// merge. Whether the result is manifold is for the rebuild to decide.
///
/// @param[in] vertices  at least two distinct vertices
/// @return why the merge is not possible, or empty
std::string merge_vertices(const Mesh& mesh, const MeshAdjacency& adjacency,
                           const std::vector<uint32_t>& vertices, MeshDiff& diff);

}  // namespace ballmouse::sculpt
