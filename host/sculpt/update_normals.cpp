#include "host/sculpt/update_normals.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <glm/glm.hpp>

#include "host/sculpt/face_vector_area.h"
#include "host/sculpt/parallel_for.h"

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

// moved and the vertices of the faces, ascending.
std::vector<uint32_t> vertices_of(const MeshAdjacency& adjacency,
                                  const std::vector<uint32_t>& moved,
                                  const std::vector<uint32_t>& faces) {
  return ascending_set(adjacency.vertex_count(), moved.size() + 3 * faces.size(), [&](auto add) {
    for (const uint32_t v : moved)
      add(v);
    for (const uint32_t face : faces)
      for (uint32_t k = adjacency.face_offsets[face]; k < adjacency.face_offsets[face + 1]; ++k)
        add(adjacency.face_vertices[k]);
  });
}

// The normals of the faces and vertices (each list ascending; the faces are all those around
// the vertices that changed), each face's vector area computed again for each of its vertices.
void update_region_normals(const MeshAdjacency& adjacency, const std::vector<uint32_t>& faces,
                           const std::vector<uint32_t>& vertices, Mesh& mesh) {
  const Point* points = mesh.points();
  Normal* face_normals = mesh.property(mesh.face_normals_pph()).data_vector().data();
  Normal* vertex_normals = mesh.property(mesh.vertex_normals_pph()).data_vector().data();
  parallel_for(faces.size(), [&](size_t begin, size_t end) {
    for (size_t k = begin; k < end; ++k)
      face_normals[faces[k]] =
          normalized_or_zero(as_vec3(face_vector_area(points, adjacency, faces[k])));
  });
  parallel_for(vertices.size(), [&](size_t begin, size_t end) {
    for (size_t i = begin; i < end; ++i) {
      const uint32_t v = vertices[i];
      glm::vec3 sum(0.0f);
      for (uint32_t k = adjacency.vertex_face_offsets[v]; k < adjacency.vertex_face_offsets[v + 1];
           ++k)
        sum += as_vec3(face_vector_area(points, adjacency, adjacency.vertex_faces[k]));
      vertex_normals[v] = normalized_or_zero(sum);
    }
  });
}

// Whether moved (ascending, no repeats) names every vertex.
bool every_vertex(const MeshAdjacency& adjacency, const std::vector<uint32_t>& moved) {
  return moved.size() == adjacency.vertex_count() &&
         std::adjacent_find(moved.begin(), moved.end(), std::greater_equal<>()) == moved.end();
}

}  // namespace

void update_normals(const MeshAdjacency& adjacency, Mesh& mesh) {
  // Each face's vector area once, kept in its normal's place until the vertices have summed
  // them: no array of the whole mesh to allocate (fresh memory is slow to touch).
  const Point* points = mesh.points();
  Normal* face_normals = mesh.property(mesh.face_normals_pph()).data_vector().data();
  Normal* vertex_normals = mesh.property(mesh.vertex_normals_pph()).data_vector().data();
  parallel_for(adjacency.face_count(), [&](size_t begin, size_t end) {
    for (size_t face = begin; face < end; ++face)
      face_normals[face] = face_vector_area(points, adjacency, static_cast<uint32_t>(face));
  });
  parallel_for(adjacency.vertex_count(), [&](size_t begin, size_t end) {
    for (size_t v = begin; v < end; ++v) {
      glm::vec3 sum(0.0f);
      for (uint32_t k = adjacency.vertex_face_offsets[v]; k < adjacency.vertex_face_offsets[v + 1];
           ++k)
        sum += as_vec3(face_normals[adjacency.vertex_faces[k]]);
      vertex_normals[v] = normalized_or_zero(sum);
    }
  });
  parallel_for(adjacency.face_count(), [&](size_t begin, size_t end) {
    for (size_t face = begin; face < end; ++face)
      face_normals[face] = normalized_or_zero(as_vec3(face_normals[face]));
  });
}

std::vector<uint32_t> normal_region(const MeshAdjacency& adjacency,
                                    const std::vector<uint32_t>& moved) {
  if (every_vertex(adjacency, moved)) return moved;
  return vertices_of(adjacency, moved, faces_around(adjacency, moved));
}

void update_normals(const MeshAdjacency& adjacency, const std::vector<uint32_t>& moved,
                    Mesh& mesh) {
  // Every face and vertex: the same normals as recomputing each one's own.
  if (every_vertex(adjacency, moved)) {
    update_normals(adjacency, mesh);
    return;
  }
  const std::vector<uint32_t> faces = faces_around(adjacency, moved);
  update_region_normals(adjacency, faces, vertices_of(adjacency, moved, faces), mesh);
}

}  // namespace ballmouse::sculpt
