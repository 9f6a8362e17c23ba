#include "host/sculpt/face_vector_area.h"

#include <glm/glm.hpp>

namespace ballmouse::sculpt {

Point face_vector_area(const Point* points, const MeshAdjacency& adjacency, uint32_t face) {
  // Plain float arithmetic: OpenMesh's vector operators are not reliably inlined.
  auto load = [&](uint32_t v) { return glm::vec3(points[v][0], points[v][1], points[v][2]); };
  const uint32_t* vertices = adjacency.face_vertices.data() + adjacency.face_offsets[face];
  const uint32_t count = adjacency.face_offsets[face + 1] - adjacency.face_offsets[face];
  const glm::vec3 origin = load(vertices[0]);
  glm::vec3 sum(0.0f);
  for (uint32_t k = 1; k + 1 < count; ++k)
    sum += glm::cross(load(vertices[k]) - origin, load(vertices[k + 1]) - origin);
  return {sum.x, sum.y, sum.z};
}

}  // namespace ballmouse::sculpt
