#include "host/sculpt/fill_holes.h"

namespace ballmouse::sculpt {

std::string fill_holes(const Mesh& mesh, const std::vector<uint8_t>& selected_vertices,
                       MeshDiff& diff) {
  diff = MeshDiff{};
  std::vector<uint8_t> visited(mesh.n_halfedges(), 0);
  std::vector<uint32_t> loop;
  auto next_face = static_cast<uint32_t>(mesh.n_faces());
  for (const auto start : mesh.halfedges()) {
    if (!start.is_boundary() || visited[start.idx()] != 0) continue;
    loop.clear();
    bool all_selected = true;
    auto halfedge = start;
    do {
      visited[halfedge.idx()] = 1;
      const auto vertex = static_cast<uint32_t>(halfedge.from().idx());
      all_selected = all_selected && selected_vertices[vertex] != 0;
      loop.push_back(vertex);
      halfedge = halfedge.next();
    } while (halfedge != start && loop.size() <= mesh.n_halfedges());
    if (all_selected && loop.size() >= 3)
      diff.inserted_faces.add(next_face++, loop.data(), loop.size());
  }
  if (diff.inserted_faces.size() == 0)
    return "no hole to fill: select every vertex of a boundary loop";
  return {};
}

}  // namespace ballmouse::sculpt
