// Split face: cut a face in two along a new edge between two of its corners that are not
// already neighbours.
#pragma once

#include <cstdint>
#include <string>

#include "host/sculpt/adjacency.h"
#include "host/sculpt/mesh_diff.h"

namespace ballmouse::sculpt {

/// The face keeps its place with the corners from a to b; the part from b back to a is
/// appended as a new face.
///
/// @return why the split is not possible, or empty
std::string split_face(const MeshAdjacency& adjacency, uint32_t a, uint32_t b, MeshDiff& diff);

}  // namespace ballmouse::sculpt
