#include "host/sculpt/adjacency.h"

#include <algorithm>

namespace ballmouse::sculpt {
namespace {

// Fills offsets/values from (key, value) pairs produced by emit(push) in any key order; values
// of one key keep the order they were emitted in.
template <typename Emit>
void fill_csr(size_t key_count, Emit emit, std::vector<uint32_t>& offsets,
              std::vector<uint32_t>& values) {
  offsets.assign(key_count + 1, 0);
  emit([&](uint32_t key, uint32_t) { ++offsets[key + 1]; });
  for (size_t key = 0; key < key_count; ++key)
    offsets[key + 1] += offsets[key];
  values.resize(offsets[key_count]);
  std::vector<uint32_t> cursor(offsets.begin(), offsets.end() - 1);
  emit([&](uint32_t key, uint32_t value) { values[cursor[key]++] = value; });
}

}  // namespace

void build_adjacency(const Mesh& mesh, MeshAdjacency& adjacency) {
  const size_t vertex_count = mesh.n_vertices();
  adjacency.face_offsets.assign(1, 0);
  adjacency.face_offsets.reserve(mesh.n_faces() + 1);
  adjacency.face_vertices.clear();
  adjacency.face_vertices.reserve(mesh.n_halfedges() / 2 + 3 * mesh.n_faces() / 2);
  // A face's vertices from its first: the face's halfedge ends at it (as fv_range walks).
  for (size_t f = 0; f < mesh.n_faces(); ++f) {
    const auto first = mesh.halfedge_handle(mesh.face_handle(static_cast<int>(f)));
    auto halfedge = first;
    do {
      adjacency.face_vertices.push_back(
          static_cast<uint32_t>(mesh.to_vertex_handle(halfedge).idx()));
      halfedge = mesh.next_halfedge_handle(halfedge);
    } while (halfedge != first);
    adjacency.face_offsets.push_back(static_cast<uint32_t>(adjacency.face_vertices.size()));
  }

  const auto& face_offsets = adjacency.face_offsets;
  const auto& face_vertices = adjacency.face_vertices;
  fill_csr(
      vertex_count,
      [&](auto push) {
        for (uint32_t face = 0; face + 1 < face_offsets.size(); ++face)
          for (uint32_t corner = face_offsets[face]; corner < face_offsets[face + 1]; ++corner)
            push(face_vertices[corner], face);
      },
      adjacency.vertex_face_offsets, adjacency.vertex_faces);

  // Every edge lies on a face, so the face sides give all of them (inner ones twice).
  fill_csr(
      vertex_count,
      [&](auto push) {
        for (uint32_t face = 0; face + 1 < face_offsets.size(); ++face) {
          const uint32_t begin = face_offsets[face];
          const uint32_t count = face_offsets[face + 1] - begin;
          for (uint32_t k = 0; k < count; ++k) {
            const uint32_t a = face_vertices[begin + k];
            const uint32_t b = face_vertices[begin + (k + 1) % count];
            push(a, b);
            push(b, a);
          }
        }
      },
      adjacency.neighbour_offsets, adjacency.neighbours);
  // Sorted and without the repeats, compacted in place.
  uint32_t kept = 0;
  for (size_t v = 0; v < vertex_count; ++v) {
    const auto begin = adjacency.neighbours.begin() + adjacency.neighbour_offsets[v];
    const auto end = adjacency.neighbours.begin() + adjacency.neighbour_offsets[v + 1];
    std::sort(begin, end);
    const auto unique_end = std::unique(begin, end);
    adjacency.neighbour_offsets[v] = kept;
    kept = static_cast<uint32_t>(std::copy(begin, unique_end, adjacency.neighbours.begin() + kept) -
                                 adjacency.neighbours.begin());
  }
  adjacency.neighbour_offsets[vertex_count] = kept;
  adjacency.neighbours.resize(kept);
}

MeshArrays to_mesh_arrays(const Mesh& mesh, const MeshAdjacency& adjacency) {
  MeshArrays arrays;
  const Point* points = mesh.points();
  arrays.points.assign(points, points + mesh.n_vertices());
  arrays.face_offsets = adjacency.face_offsets;
  arrays.face_vertices = adjacency.face_vertices;
  return arrays;
}

}  // namespace ballmouse::sculpt
