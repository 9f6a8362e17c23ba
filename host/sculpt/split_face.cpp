#include "host/sculpt/split_face.h"

#include <vector>

namespace ballmouse::sculpt {

std::string split_face(const MeshAdjacency& adjacency, uint32_t a, uint32_t b, MeshDiff& diff) {
  diff = MeshDiff{};
  if (a == b) return "a face is split between two different vertices";
  for (uint32_t k = adjacency.vertex_face_offsets[a]; k < adjacency.vertex_face_offsets[a + 1];
       ++k) {
    const uint32_t face = adjacency.vertex_faces[k];
    const uint32_t* corners = adjacency.face_vertices.data() + adjacency.face_offsets[face];
    const uint32_t count = adjacency.face_offsets[face + 1] - adjacency.face_offsets[face];
    uint32_t at_a = count;
    uint32_t at_b = count;
    for (uint32_t i = 0; i < count; ++i) {
      if (corners[i] == a) at_a = i;
      if (corners[i] == b) at_b = i;
    }
    if (at_b == count) continue;
    const uint32_t gap = (at_b + count - at_a) % count;
    if (gap == 1 || gap == count - 1)
      return "vertices " + std::to_string(a) + " and " + std::to_string(b) +
             " are already joined by an edge of face " + std::to_string(face);
    std::vector<uint32_t> first;
    std::vector<uint32_t> second;
    for (uint32_t i = at_a;; i = (i + 1) % count) {
      first.push_back(corners[i]);
      if (i == at_b) break;
    }
    for (uint32_t i = at_b;; i = (i + 1) % count) {
      second.push_back(corners[i]);
      if (i == at_a) break;
    }
    diff.removed_faces.add(face, corners, count);
    diff.inserted_faces.add(face, first.data(), first.size());
    diff.inserted_faces.add(static_cast<uint32_t>(adjacency.face_count()), second.data(),
                            second.size());
    return {};
  }
  return "vertices " + std::to_string(a) + " and " + std::to_string(b) + " share no face";
}

}  // namespace ballmouse::sculpt
