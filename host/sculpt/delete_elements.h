// Delete: the selected faces, the faces on selected edges and around selected vertices, the
// selected vertices, and the vertices this leaves without any face.
#pragma once

#include <string>

#include "host/sculpt/adjacency.h"
#include "host/sculpt/mesh.h"
#include "host/sculpt/mesh_diff.h"
#include "host/sculpt/selection.h"

namespace ballmouse::sculpt {

/// @return why nothing can be deleted (an empty selection), or empty
std::string delete_elements(const Mesh& mesh, const MeshAdjacency& adjacency,
                            const Selection& selection, MeshDiff& diff);

}  // namespace ballmouse::sculpt
