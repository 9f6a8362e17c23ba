// Builds the halfedge mesh from plain arrays, skipping (and counting) every face a halfedge mesh
// cannot hold, so that bad input gives a report instead of a broken mesh.
#pragma once

#include <cstddef>
#include <string>

#include "host/sculpt/mesh.h"

namespace ballmouse::sculpt {

struct BuildReport {
  size_t faces_too_small = 0;           // fewer than three vertices
  size_t faces_out_of_range = 0;        // a vertex index past the end of the point list
  size_t faces_repeating_a_vertex = 0;  // the same vertex twice in one face
  // The face would need a complex edge (an edge with faces on both sides already) or a complex
  // vertex (a vertex that is not on a boundary); usually neighbours with opposite winding.
  size_t faces_non_manifold = 0;
  std::string first_problem;  // "face 12 (vertices 3 9 4): ...", empty when nothing was skipped

  size_t skipped() const;
  // One sentence for the user, e.g. "skipped 3 of 120 faces: 2 would make the mesh non-manifold
  // (complex edge or vertex), 1 repeats a vertex; first: face 12 ...". Empty if none skipped.
  std::string describe(size_t face_count) const;
};

/// Replaces mesh by the points of arrays, in order, and every face of arrays that keeps the
/// mesh valid, in order. Normals are left for update_normals().
///
/// @param[in] arrays  points and faces
/// @param[out] mesh   the halfedge mesh
/// @return what was skipped and why
BuildReport build_mesh(const MeshArrays& arrays, Mesh& mesh);

}  // namespace ballmouse::sculpt
