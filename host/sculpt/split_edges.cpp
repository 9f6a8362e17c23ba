#include "host/sculpt/split_edges.h"

#include <algorithm>
#include <map>

namespace ballmouse::sculpt {

std::string split_edges(const Mesh& mesh, const MeshAdjacency& adjacency,
                        const std::vector<std::pair<uint32_t, uint32_t>>& edges, MeshDiff& diff) {
  diff = MeshDiff{};
  if (edges.empty()) return "no edge to split: select an edge or its two vertices";
  auto next_vertex = static_cast<uint32_t>(mesh.n_vertices());
  std::map<uint32_t, std::vector<uint32_t>> changed;  // face -> its corners so far
  for (const auto& [a, b] : edges) {
    const auto halfedge = mesh.find_halfedge(mesh.vertex_handle(static_cast<int>(a)),
                                             mesh.vertex_handle(static_cast<int>(b)));
    if (!halfedge.is_valid())
      return "vertices " + std::to_string(a) + " and " + std::to_string(b) +
             " are not joined by an edge";
    const Point midpoint = (mesh.point(mesh.vertex_handle(static_cast<int>(a))) +
                            mesh.point(mesh.vertex_handle(static_cast<int>(b)))) *
                           0.5f;
    const uint32_t middle = next_vertex++;
    diff.inserted_vertices.push_back(middle);
    diff.inserted_positions.push_back(midpoint);
    for (const auto side : {halfedge, mesh.opposite_halfedge_handle(halfedge)}) {
      const auto face_handle = mesh.face_handle(side);
      if (!face_handle.is_valid()) continue;
      const auto face = static_cast<uint32_t>(face_handle.idx());
      auto [entry, fresh] = changed.try_emplace(face);
      if (fresh)
        entry->second.assign(adjacency.face_vertices.begin() + adjacency.face_offsets[face],
                             adjacency.face_vertices.begin() + adjacency.face_offsets[face + 1]);
      std::vector<uint32_t>& corners = entry->second;
      const auto from = static_cast<uint32_t>(mesh.from_vertex_handle(side).idx());
      const auto to = static_cast<uint32_t>(mesh.to_vertex_handle(side).idx());
      for (size_t k = 0; k < corners.size(); ++k)
        if (corners[k] == from && corners[(k + 1) % corners.size()] == to) {
          corners.insert(corners.begin() + static_cast<std::ptrdiff_t>(k + 1), middle);
          break;
        }
    }
  }
  // Each changed face is removed and inserted again at its own place.
  for (const auto& [face, corners] : changed) {
    diff.removed_faces.add(face, adjacency.face_vertices.data() + adjacency.face_offsets[face],
                           adjacency.face_offsets[face + 1] - adjacency.face_offsets[face]);
    diff.inserted_faces.add(face, corners.data(), corners.size());
  }
  return {};
}

}  // namespace ballmouse::sculpt
