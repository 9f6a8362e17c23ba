#include "host/sculpt/carry_selection.h"

#include <optional>

namespace ballmouse::sculpt {
namespace {

std::optional<uint32_t> edge_between(const Mesh& mesh, uint32_t a, uint32_t b) {
  if (a >= mesh.n_vertices() || b >= mesh.n_vertices()) return std::nullopt;
  const auto halfedge = mesh.find_halfedge(mesh.vertex_handle(static_cast<int>(a)),
                                           mesh.vertex_handle(static_cast<int>(b)));
  if (!halfedge.is_valid()) return std::nullopt;
  return static_cast<uint32_t>(mesh.edge_handle(halfedge).idx());
}

}  // namespace

void carry_selection(const Selection& from, const Mesh& from_mesh, const MeshDiff& diff,
                     const Mesh& to_mesh, const LostSelection* restore, Selection& to,
                     LostSelection* lost) {
  to.reset(to_mesh.n_vertices(), to_mesh.n_edges(), to_mesh.n_faces());
  const std::vector<uint32_t> vertex_map =
      surviving_rows(from.vertices.size(), diff.removed_vertices, diff.inserted_vertices);
  const std::vector<uint32_t> face_map =
      surviving_rows(from.faces.size(), diff.removed_faces.indices, diff.inserted_faces.indices);
  for (uint32_t v = 0; v < from.vertices.size(); ++v) {
    if (from.vertices[v] == 0) continue;
    if (vertex_map[v] != kRemoved)
      to.vertices[vertex_map[v]] = 1;
    else if (lost != nullptr)
      lost->vertices.push_back(v);
  }
  for (uint32_t f = 0; f < from.faces.size(); ++f) {
    if (from.faces[f] == 0) continue;
    if (face_map[f] != kRemoved)
      to.faces[face_map[f]] = 1;
    else if (lost != nullptr)
      lost->faces.push_back(f);
  }
  for (uint32_t e = 0; e < from.edges.size(); ++e) {
    if (from.edges[e] == 0) continue;
    const auto halfedge = from_mesh.halfedge_handle(from_mesh.edge_handle(static_cast<int>(e)), 0);
    const auto a = static_cast<uint32_t>(from_mesh.from_vertex_handle(halfedge).idx());
    const auto b = static_cast<uint32_t>(from_mesh.to_vertex_handle(halfedge).idx());
    const auto edge = vertex_map[a] != kRemoved && vertex_map[b] != kRemoved
                          ? edge_between(to_mesh, vertex_map[a], vertex_map[b])
                          : std::nullopt;
    if (edge)
      to.edges[*edge] = 1;
    else if (lost != nullptr)
      lost->edges.emplace_back(a, b);
  }
  if (restore == nullptr) return;
  for (const uint32_t v : restore->vertices)
    to.vertices[v] = 1;
  for (const uint32_t f : restore->faces)
    to.faces[f] = 1;
  for (const auto& [a, b] : restore->edges)
    if (const auto edge = edge_between(to_mesh, a, b)) to.edges[*edge] = 1;
}

}  // namespace ballmouse::sculpt
