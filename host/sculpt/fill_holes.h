// Fill hole: one new face over each boundary loop whose vertices are all selected.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "host/sculpt/mesh.h"
#include "host/sculpt/mesh_diff.h"

namespace ballmouse::sculpt {

/// The new face runs along the loop's boundary halfedges, so it takes the winding of its
/// neighbours.
///
/// @param[in] selected_vertices  one flag per vertex
/// @return why nothing can be filled (no fully selected loop), or empty
std::string fill_holes(const Mesh& mesh, const std::vector<uint8_t>& selected_vertices,
                       MeshDiff& diff);

}  // namespace ballmouse::sculpt
