// The selection across a topology edit: surviving elements stay selected, new ones start
// unselected, and what the edit removed is recorded so that undo can bring it back.
#pragma once

#include <cstdint>
#include <utility>
#include <vector>

#include "host/sculpt/mesh.h"
#include "host/sculpt/mesh_diff.h"
#include "host/sculpt/selection.h"

namespace ballmouse::sculpt {

// Selected elements an edit removed, numbered as before it (edges by their two vertices).
struct LostSelection {
  std::vector<uint32_t> vertices;
  std::vector<uint32_t> faces;
  std::vector<std::pair<uint32_t, uint32_t>> edges;

  size_t bytes() const { return 4 * (vertices.size() + faces.size()) + 8 * edges.size(); }
};

/// @param[in] from       the selection on from_mesh
/// @param[in] diff       the edit that turned from_mesh into to_mesh
/// @param[in] restore    selected elements to bring back, numbered as in to_mesh (undo), or null
/// @param[out] to        the selection on to_mesh
/// @param[out] lost      what was selected and did not survive, or null
void carry_selection(const Selection& from, const Mesh& from_mesh, const MeshDiff& diff,
                     const Mesh& to_mesh, const LostSelection* restore, Selection& to,
                     LostSelection* lost);

}  // namespace ballmouse::sculpt
