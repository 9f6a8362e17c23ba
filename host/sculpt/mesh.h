// The sculpted mesh: an OpenMesh polygon mesh with vertex and face normals, and the plain-array
// form (points plus face lists) that files, primitives and topology edits are written in.
//
// Vertex and face indices are the element order of the arrays and of every saved file; the
// session log refers to vertices by these 0-based indices.
#pragma once

#include <OpenMesh/Core/Mesh/PolyMesh_ArrayKernelT.hh>
#include <cstddef>
#include <cstdint>
#include <initializer_list>
#include <vector>

namespace ballmouse::sculpt {

struct MeshTraits : OpenMesh::DefaultTraits {
  VertexAttributes(OpenMesh::Attributes::Normal);
  FaceAttributes(OpenMesh::Attributes::Normal);
};

using Mesh = OpenMesh::PolyMesh_ArrayKernelT<MeshTraits>;
using Point = Mesh::Point;  // OpenMesh::Vec3f, 12 bytes
using Normal = Mesh::Normal;

// Face f is face_vertices[face_offsets[f] .. face_offsets[f + 1]), counter-clockwise seen from
// outside, starting at the vertex a file lists first.
struct MeshArrays {
  std::vector<Point> points;
  std::vector<uint32_t> face_offsets{0};
  std::vector<uint32_t> face_vertices;

  size_t face_count() const { return face_offsets.size() - 1; }
  size_t face_size(size_t face) const { return face_offsets[face + 1] - face_offsets[face]; }
  const uint32_t* face_begin(size_t face) const {
    return face_vertices.data() + face_offsets[face];
  }

  void add_face(std::initializer_list<uint32_t> vertices);
  void add_face(const uint32_t* vertices, size_t count);
};

}  // namespace ballmouse::sculpt
