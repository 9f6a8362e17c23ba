#include "host/sculpt/mesh.h"

namespace ballmouse::sculpt {

void MeshArrays::add_face(std::initializer_list<uint32_t> vertices) {
  add_face(vertices.begin(), vertices.size());
}

void MeshArrays::add_face(const uint32_t* vertices, size_t count) {
  face_vertices.insert(face_vertices.end(), vertices, vertices + count);
  face_offsets.push_back(static_cast<uint32_t>(face_vertices.size()));
}

}  // namespace ballmouse::sculpt
