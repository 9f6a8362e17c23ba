#include "host/sculpt/delete_elements.h"

#include <vector>

namespace ballmouse::sculpt {

std::string delete_elements(const Mesh& mesh, const MeshAdjacency& adjacency,
                            const Selection& selection, MeshDiff& diff) {
  diff = MeshDiff{};
  const size_t vertex_count = adjacency.vertex_count();
  const size_t face_count = adjacency.face_count();
  std::vector<uint8_t> doomed_faces = selection.faces;
  doomed_faces.resize(face_count, 0);
  for (uint32_t e = 0; e < selection.edges.size(); ++e) {
    if (selection.edges[e] == 0) continue;
    for (int side = 0; side < 2; ++side) {
      const auto face =
          mesh.face_handle(mesh.halfedge_handle(mesh.edge_handle(static_cast<int>(e)), side));
      if (face.is_valid()) doomed_faces[face.idx()] = 1;
    }
  }
  for (uint32_t v = 0; v < vertex_count; ++v)
    if (selection.vertices[v] != 0)
      for (uint32_t k = adjacency.vertex_face_offsets[v]; k < adjacency.vertex_face_offsets[v + 1];
           ++k)
        doomed_faces[adjacency.vertex_faces[k]] = 1;

  const Point* points = mesh.points();
  for (uint32_t v = 0; v < vertex_count; ++v) {
    const uint32_t begin = adjacency.vertex_face_offsets[v];
    const uint32_t end = adjacency.vertex_face_offsets[v + 1];
    bool keeps_a_face = false;
    for (uint32_t k = begin; k < end && !keeps_a_face; ++k)
      keeps_a_face = doomed_faces[adjacency.vertex_faces[k]] == 0;
    const bool orphaned = begin < end && !keeps_a_face;
    if (selection.vertices[v] != 0 || orphaned) {
      diff.removed_vertices.push_back(v);
      diff.removed_positions.push_back(points[v]);
    }
  }
  for (uint32_t f = 0; f < face_count; ++f)
    if (doomed_faces[f] != 0)
      diff.removed_faces.add(f, adjacency.face_vertices.data() + adjacency.face_offsets[f],
                             adjacency.face_offsets[f + 1] - adjacency.face_offsets[f]);
  if (diff.empty()) return "nothing to delete: the selection is empty";
  return {};
}

}  // namespace ballmouse::sculpt
