// Polygonize: a new face from vertices in the order the user gave them (paper 4).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "host/sculpt/adjacency.h"
#include "host/sculpt/mesh_diff.h"

namespace ballmouse::sculpt {

/// The diff that appends the face (vertices in order). Whether it keeps the mesh manifold is
/// for the rebuild to decide; the session then tries the reverse order before refusing.
///
/// @param[in] vertices  at least three distinct existing vertices
/// @return why the face cannot be made, or empty
std::string polygonize(const MeshAdjacency& adjacency, const std::vector<uint32_t>& vertices,
                       MeshDiff& diff);

}  // namespace ballmouse::sculpt
