#include "host/sculpt/mirror_plane.h"

#include <cmath>
#include <limits>

namespace ballmouse::sculpt {
namespace {

glm::dvec3 as_dvec3(const Point& p) {
  return {p[0], p[1], p[2]};
}

}  // namespace

double mirror_tolerance(const SpatialIndex& index) {
  if (index.vertex_tree.empty()) return 0.0;
  const Box& box = index.vertex_tree.nodes[0].box;
  return 1e-5 * glm::length(glm::dvec3(box.hi) - glm::dvec3(box.lo));
}

std::optional<uint32_t> mirror_partner(const Point* points, const SpatialIndex& index,
                                       const MirrorPlane& plane, double tolerance,
                                       uint32_t vertex) {
  const glm::dvec3 image = plane.reflect_point(as_dvec3(points[vertex]));
  std::optional<uint32_t> best;
  double best_distance = std::numeric_limits<double>::infinity();
  const Bvh& tree = index.vertex_tree;
  if (tree.empty()) return best;
  std::vector<uint32_t> stack{0};
  while (!stack.empty()) {
    const BvhNode& node = tree.nodes[stack.back()];
    stack.pop_back();
    const glm::dvec3 outside =
        glm::max(glm::max(glm::dvec3(node.box.lo) - image, image - glm::dvec3(node.box.hi)),
                 glm::dvec3(0.0));
    if (glm::length(outside) > tolerance) continue;
    if (node.count == 0) {
      stack.push_back(node.first);
      stack.push_back(node.first + 1);
      continue;
    }
    for (uint32_t k = 0; k < node.count; ++k) {
      const uint32_t candidate = tree.items[node.first + k];
      const double distance = glm::length(as_dvec3(points[candidate]) - image);
      if (distance <= tolerance &&
          (distance < best_distance || (distance == best_distance && candidate < *best))) {
        best = candidate;
        best_distance = distance;
      }
    }
  }
  return best;
}

}  // namespace ballmouse::sculpt
