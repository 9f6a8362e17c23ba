// Compact adjacency arrays (offsets plus indices) built once per topology: the hot loops of
// normals, deformation and selection read these instead of circulating the halfedge mesh
// (docs/sculpting.md §5.3).
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "host/sculpt/mesh.h"

namespace ballmouse::sculpt {

struct MeshAdjacency {
  // Face f's vertices in order: face_vertices[face_offsets[f] .. face_offsets[f + 1]).
  std::vector<uint32_t> face_offsets{0};
  std::vector<uint32_t> face_vertices;
  // The faces around vertex v, ascending: vertex_faces[vertex_face_offsets[v] .. [v + 1]).
  std::vector<uint32_t> vertex_face_offsets{0};
  std::vector<uint32_t> vertex_faces;
  // The vertices joined to v by an edge, ascending.
  std::vector<uint32_t> neighbour_offsets{0};
  std::vector<uint32_t> neighbours;

  size_t vertex_count() const { return vertex_face_offsets.size() - 1; }
  size_t face_count() const { return face_offsets.size() - 1; }
};

/// @param[in] mesh        a valid halfedge mesh
/// @param[out] adjacency  its faces, vertex-face and vertex-vertex adjacency
void build_adjacency(const Mesh& mesh, MeshAdjacency& adjacency);

/// The mesh as plain arrays (points and the face lists of adjacency), e.g. for a topology edit.
MeshArrays to_mesh_arrays(const Mesh& mesh, const MeshAdjacency& adjacency);

}  // namespace ballmouse::sculpt
