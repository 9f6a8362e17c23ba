#include "host/sculpt/merge_vertices.h"

#include <algorithm>
#include <glm/glm.hpp>

namespace ballmouse::sculpt {

std::string merge_vertices(const Mesh& mesh, const MeshAdjacency& adjacency,
                           const std::vector<uint32_t>& vertices, MeshDiff& diff) {
  diff = MeshDiff{};
  std::vector<uint32_t> merged = vertices;
  std::sort(merged.begin(), merged.end());
  merged.erase(std::unique(merged.begin(), merged.end()), merged.end());
  if (merged.size() < 2) return "merging needs at least two vertices";
  const uint32_t kept = merged.front();
  const Point* points = mesh.points();
  glm::dvec3 centroid(0.0);
  for (const uint32_t v : merged)
    centroid += glm::dvec3(points[v][0], points[v][1], points[v][2]);
  centroid /= static_cast<double>(merged.size());
  const Point position(static_cast<float>(centroid.x), static_cast<float>(centroid.y),
                       static_cast<float>(centroid.z));

  // The kept vertex moves: removed and inserted at its own place. The others go.
  for (const uint32_t v : merged) {
    diff.removed_vertices.push_back(v);
    diff.removed_positions.push_back(points[v]);
  }
  diff.inserted_vertices.push_back(kept);
  diff.inserted_positions.push_back(position);

  auto is_merged = [&](uint32_t v) { return std::binary_search(merged.begin(), merged.end(), v); };
  // After the edit a vertex moves down past the merged ones below it, except kept, which stays.
  auto renumbered = [&](uint32_t v) {
    if (is_merged(v)) return kept;
    const auto below =
        static_cast<uint32_t>(std::lower_bound(merged.begin(), merged.end(), v) - merged.begin());
    return v > kept ? v - below + 1 : v;
  };

  std::vector<uint32_t> faces;
  for (const uint32_t v : merged)
    faces.insert(faces.end(), adjacency.vertex_faces.begin() + adjacency.vertex_face_offsets[v],
                 adjacency.vertex_faces.begin() + adjacency.vertex_face_offsets[v + 1]);
  std::sort(faces.begin(), faces.end());
  faces.erase(std::unique(faces.begin(), faces.end()), faces.end());

  // Faces numbered after the edit: removed faces shift the later ones down.
  std::vector<uint32_t> corners;
  uint32_t removed_so_far = 0;
  for (const uint32_t face : faces) {
    const uint32_t* original = adjacency.face_vertices.data() + adjacency.face_offsets[face];
    const uint32_t count = adjacency.face_offsets[face + 1] - adjacency.face_offsets[face];
    corners.clear();
    for (uint32_t k = 0; k < count; ++k) {
      const uint32_t v = renumbered(original[k]);
      if (corners.empty() || corners.back() != v) corners.push_back(v);
    }
    while (corners.size() > 1 && corners.front() == corners.back())
      corners.pop_back();
    if (std::count(corners.begin(), corners.end(), kept) > 1)
      return "merging would make face " + std::to_string(face) + " pass through one vertex twice";
    diff.removed_faces.add(face, original, count);
    if (corners.size() < 3) {
      ++removed_so_far;
      continue;
    }
    diff.inserted_faces.add(face - removed_so_far, corners.data(), corners.size());
  }
  return {};
}

}  // namespace ballmouse::sculpt
