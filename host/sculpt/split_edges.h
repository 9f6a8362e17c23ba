// Split edge: a new vertex at the midpoint of each given edge, inserted into the faces on both
// sides (which gain a corner; a triangle becomes a quad).
#pragma once

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "host/sculpt/adjacency.h"
#include "host/sculpt/mesh.h"
#include "host/sculpt/mesh_diff.h"

namespace ballmouse::sculpt {

/// @param[in] edges  pairs of vertices joined by an edge; each new vertex is appended, in order
/// @return why an edge cannot be split, or empty
std::string split_edges(const Mesh& mesh, const MeshAdjacency& adjacency,
                        const std::vector<std::pair<uint32_t, uint32_t>>& edges, MeshDiff& diff);

}  // namespace ballmouse::sculpt
