// Vertex and face normals from the current positions. One definition for the whole mesh and for
// a touched region, so that recomputing a region gives the same bits as recomputing everything:
// - a face's normal is its vector area (face_vector_area) normalised;
// - a vertex's normal is the sum of the vector areas of its faces, added in ascending face
//   order, normalised (area-weighted);
// - zero where the vector is zero (degenerate faces, isolated vertices).
#pragma once

#include <cstdint>
#include <vector>

#include "host/sculpt/adjacency.h"
#include "host/sculpt/mesh.h"

namespace ballmouse::sculpt {

/// Every vertex and face normal of mesh.
void update_normals(const MeshAdjacency& adjacency, Mesh& mesh);

/// Only the normals that depend on the positions of the moved vertices: the faces around them
/// and the vertices of those faces.
///
/// @param[in] moved  vertex indices, in any order, repeats allowed
void update_normals(const MeshAdjacency& adjacency, const std::vector<uint32_t>& moved, Mesh& mesh);

/// The vertices whose normal depends on the positions of moved (the vertices of the faces around
/// them, and moved itself), ascending.
std::vector<uint32_t> normal_region(const MeshAdjacency& adjacency,
                                    const std::vector<uint32_t>& moved);

}  // namespace ballmouse::sculpt
