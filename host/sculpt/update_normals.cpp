#include "host/sculpt/update_normals.h"

#include <algorithm>
#include <cmath>
#include <glm/glm.hpp>

#include "host/sculpt/face_vector_area.h"

namespace ballmouse::sculpt {
namespace {

glm::vec3 as_vec3(const Point& p) {
  return {p[0], p[1], p[2]};
}

Normal normalized_or_zero(const glm::vec3& v) {
  const float length = std::sqrt(glm::dot(v, v));
  if (!(length > 0.0f)) return {0.0f, 0.0f, 0.0f};
  return {v.x / length, v.y / length, v.z / length};
}

void sort_unique(std::vector<uint32_t>& values) {
  std::sort(values.begin(), values.end());
  values.erase(std::unique(values.begin(), values.end()), values.end());
}

// Indices of a set given as a list with repeats, ascending. Large sets are marked in a flag
// array instead of sorted.
template <typename Emit>
std::vector<uint32_t> ascending_set(size_t universe, size_t expected, Emit emit) {
  std::vector<uint32_t> set;
  if (expected * 16 < universe) {
    emit([&](uint32_t i) { set.push_back(i); });
    sort_unique(set);
    return set;
  }
  std::vector<uint8_t> marked(universe, 0);
  emit([&](uint32_t i) { marked[i] = 1; });
  for (uint32_t i = 0; i < universe; ++i)
    if (marked[i] != 0) set.push_back(i);
  return set;
}

std::vector<uint32_t> faces_around(const MeshAdjacency& adjacency,
                                   const std::vector<uint32_t>& vertices) {
  return ascending_set(adjacency.face_count(), 6 * vertices.size(), [&](auto add) {
    for (const uint32_t v : vertices)
      for (uint32_t k = adjacency.vertex_face_offsets[v]; k < adjacency.vertex_face_offsets[v + 1];
           ++k)
        add(adjacency.vertex_faces[k]);
  });
}

glm::vec3 vertex_area_sum(const Point* points, const MeshAdjacency& adjacency, uint32_t v) {
  glm::vec3 sum(0.0f);
  for (uint32_t k = adjacency.vertex_face_offsets[v]; k < adjacency.vertex_face_offsets[v + 1]; ++k)
    sum += as_vec3(face_vector_area(points, adjacency, adjacency.vertex_faces[k]));
  return sum;
}

}  // namespace

void update_normals(const MeshAdjacency& adjacency, Mesh& mesh) {
  const Point* points = mesh.points();
  Normal* face_normals = mesh.property(mesh.face_normals_pph()).data_vector().data();
  Normal* vertex_normals = mesh.property(mesh.vertex_normals_pph()).data_vector().data();
  const auto face_count = static_cast<uint32_t>(adjacency.face_count());
  std::vector<glm::vec3> areas(face_count);
  for (uint32_t face = 0; face < face_count; ++face) {
    areas[face] = as_vec3(face_vector_area(points, adjacency, face));
    face_normals[face] = normalized_or_zero(areas[face]);
  }
  const size_t vertex_count = adjacency.vertex_count();
  for (size_t v = 0; v < vertex_count; ++v) {
    glm::vec3 sum(0.0f);
    for (uint32_t k = adjacency.vertex_face_offsets[v]; k < adjacency.vertex_face_offsets[v + 1];
         ++k)
      sum += areas[adjacency.vertex_faces[k]];
    vertex_normals[v] = normalized_or_zero(sum);
  }
}

std::vector<uint32_t> normal_region(const MeshAdjacency& adjacency,
                                    const std::vector<uint32_t>& moved) {
  const std::vector<uint32_t> faces = faces_around(adjacency, moved);
  return ascending_set(adjacency.vertex_count(), moved.size() + 3 * faces.size(), [&](auto add) {
    for (const uint32_t v : moved)
      add(v);
    for (const uint32_t face : faces)
      for (uint32_t k = adjacency.face_offsets[face]; k < adjacency.face_offsets[face + 1]; ++k)
        add(adjacency.face_vertices[k]);
  });
}

void update_normals(const MeshAdjacency& adjacency, const std::vector<uint32_t>& moved,
                    Mesh& mesh) {
  const Point* points = mesh.points();
  Normal* face_normals = mesh.property(mesh.face_normals_pph()).data_vector().data();
  Normal* vertex_normals = mesh.property(mesh.vertex_normals_pph()).data_vector().data();
  for (const uint32_t face : faces_around(adjacency, moved))
    face_normals[face] = normalized_or_zero(as_vec3(face_vector_area(points, adjacency, face)));
  for (const uint32_t v : normal_region(adjacency, moved))
    vertex_normals[v] = normalized_or_zero(vertex_area_sum(points, adjacency, v));
}

}  // namespace ballmouse::sculpt
