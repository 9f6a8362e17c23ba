#include "host/sculpt/spatial_index.h"

#include <thread>

namespace ballmouse::sculpt {
namespace {

glm::vec3 as_glm(const Point& p) {
  return {p[0], p[1], p[2]};
}

Box triangle_box(const Point* points, const IndexedTriangle& t) {
  const glm::vec3 a = as_glm(points[t.a]);
  const glm::vec3 b = as_glm(points[t.b]);
  const glm::vec3 c = as_glm(points[t.c]);
  return {glm::min(a, glm::min(b, c)), glm::max(a, glm::max(b, c))};
}

Box point_box(const Point* points, uint32_t v) {
  return {as_glm(points[v]), as_glm(points[v])};
}

}  // namespace

void build_spatial_index(const Mesh& mesh, const MeshAdjacency& adjacency, SpatialIndex& index) {
  const Point* points = mesh.points();
  index.triangles.clear();
  index.triangles.reserve(adjacency.face_vertices.size() - 2 * adjacency.face_count());
  for (uint32_t face = 0; face < adjacency.face_count(); ++face) {
    const uint32_t* v = adjacency.face_vertices.data() + adjacency.face_offsets[face];
    const uint32_t count = adjacency.face_offsets[face + 1] - adjacency.face_offsets[face];
    for (uint32_t k = 1; k + 1 < count; ++k)
      index.triangles.push_back({face, v[0], v[k], v[k + 1]});
  }
  std::vector<Box> boxes(index.triangles.size());
  for (size_t t = 0; t < boxes.size(); ++t)
    boxes[t] = triangle_box(points, index.triangles[t]);
  build_bvh(boxes, index.triangle_tree);

  boxes.resize(mesh.n_vertices());
  for (uint32_t v = 0; v < boxes.size(); ++v)
    boxes[v] = point_box(points, v);
  build_bvh(boxes, index.vertex_tree);
}

void refit_spatial_index(const Mesh& mesh, SpatialIndex& index) {
  const Point* points = mesh.points();
  // The two trees share nothing: the vertex tree on a second core.
  std::thread vertices(
      [&] { refit_bvh([&](uint32_t v) { return point_box(points, v); }, index.vertex_tree); });
  refit_bvh([&](uint32_t t) { return triangle_box(points, index.triangles[t]); },
            index.triangle_tree);
  vertices.join();
}

}  // namespace ballmouse::sculpt
