#include "host/sculpt/polygonize.h"

#include <algorithm>

namespace ballmouse::sculpt {

std::string polygonize(const MeshAdjacency& adjacency, const std::vector<uint32_t>& vertices,
                       MeshDiff& diff) {
  diff = MeshDiff{};
  if (vertices.size() < 3) return "a face needs at least three vertices";
  std::vector<uint32_t> sorted = vertices;
  std::sort(sorted.begin(), sorted.end());
  if (std::adjacent_find(sorted.begin(), sorted.end()) != sorted.end())
    return "a face cannot use the same vertex twice";
  const auto face = static_cast<uint32_t>(adjacency.face_count());
  diff.inserted_faces.add(face, vertices.data(), vertices.size());
  return {};
}

}  // namespace ballmouse::sculpt
