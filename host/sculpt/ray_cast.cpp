#include "host/sculpt/ray_cast.h"

#include <algorithm>
#include <cmath>

namespace ballmouse::sculpt {
namespace {

glm::dvec3 as_dvec3(const Point& p) {
  return {p[0], p[1], p[2]};
}

// The ray's parameter interval inside the box (grown by a relative margin so that rounding never
// culls a triangle that intersect_triangle would hit), clipped to [s_min, s_max].
bool enters_box(const Ray& ray, const glm::dvec3& inverse, const Box& box, double s_min,
                double s_max) {
  for (int axis = 0; axis < 3; ++axis) {
    const double margin =
        1e-6 * (std::fabs(double{box.lo[axis]}) + std::fabs(double{box.hi[axis]})) + 1e-12;
    const double lo = double{box.lo[axis]} - margin;
    const double hi = double{box.hi[axis]} + margin;
    if (ray.direction[axis] == 0.0) {
      if (ray.origin[axis] < lo || ray.origin[axis] > hi) return false;
      continue;
    }
    double near = (lo - ray.origin[axis]) * inverse[axis];
    double far = (hi - ray.origin[axis]) * inverse[axis];
    if (near > far) std::swap(near, far);
    s_min = std::max(s_min, near);
    s_max = std::min(s_max, far);
    if (s_min > s_max) return false;
  }
  return true;
}

// Visits the leaves whose boxes the ray enters within [s_min, s_max()], nearer child first;
// visit(item) may lower s_max() to prune, and returns false to stop.
template <typename SMax, typename Visit>
void traverse(const Bvh& tree, const Ray& ray, double s_min, SMax s_max, Visit visit) {
  if (tree.empty()) return;
  const glm::dvec3 inverse(1.0 / ray.direction.x, 1.0 / ray.direction.y, 1.0 / ray.direction.z);
  uint32_t stack[64];
  size_t depth = 0;
  stack[depth++] = 0;
  while (depth > 0) {
    const BvhNode& node = tree.nodes[stack[--depth]];
    if (!enters_box(ray, inverse, node.box, s_min, s_max())) continue;
    if (node.count > 0) {
      for (uint32_t k = 0; k < node.count; ++k)
        if (!visit(tree.items[node.first + k])) return;
      continue;
    }
    // Push the farther child first so that the nearer is visited first.
    const BvhNode& left = tree.nodes[node.first];
    const glm::dvec3 left_centre = (glm::dvec3(left.box.lo) + glm::dvec3(left.box.hi)) * 0.5;
    const BvhNode& right = tree.nodes[node.first + 1];
    const glm::dvec3 right_centre = (glm::dvec3(right.box.lo) + glm::dvec3(right.box.hi)) * 0.5;
    const bool left_nearer = glm::dot(left_centre - right_centre, ray.direction) <= 0.0;
    stack[depth++] = left_nearer ? node.first + 1 : node.first;
    stack[depth++] = left_nearer ? node.first : node.first + 1;
  }
}

}  // namespace

std::optional<double> intersect_triangle(const Ray& ray, const glm::dvec3& a, const glm::dvec3& b,
                                         const glm::dvec3& c) {
  const glm::dvec3 edge1 = b - a;
  const glm::dvec3 edge2 = c - a;
  const glm::dvec3 p = glm::cross(ray.direction, edge2);
  const double determinant = glm::dot(edge1, p);
  if (determinant == 0.0) return std::nullopt;
  const double inverse = 1.0 / determinant;
  const glm::dvec3 to_origin = ray.origin - a;
  const double u = glm::dot(to_origin, p) * inverse;
  if (u < 0.0 || u > 1.0) return std::nullopt;
  const glm::dvec3 q = glm::cross(to_origin, edge1);
  const double v = glm::dot(ray.direction, q) * inverse;
  if (v < 0.0 || u + v > 1.0) return std::nullopt;
  return glm::dot(edge2, q) * inverse;
}

std::optional<RayHit> ray_cast(const Point* points, const SpatialIndex& index, const Ray& ray,
                               double s_min, double s_max) {
  std::optional<RayHit> best;
  double best_s = s_max;
  traverse(
      index.triangle_tree, ray, s_min, [&] { return best_s; },
      [&](uint32_t t) {
        const IndexedTriangle& triangle = index.triangles[t];
        const auto s =
            intersect_triangle(ray, as_dvec3(points[triangle.a]), as_dvec3(points[triangle.b]),
                               as_dvec3(points[triangle.c]));
        if (s && *s >= s_min && *s <= s_max &&
            (!best || *s < best->s || (*s == best->s && t < best->triangle))) {
          best = RayHit{t, triangle.face, *s};
          best_s = *s;
        }
        return true;
      });
  return best;
}

bool ray_blocked(const Point* points, const SpatialIndex& index, const Ray& ray, double s_min,
                 double s_max, const uint32_t* ignored, size_t ignored_count) {
  bool blocked = false;
  traverse(
      index.triangle_tree, ray, s_min, [&] { return s_max; },
      [&](uint32_t t) {
        const IndexedTriangle& triangle = index.triangles[t];
        if (std::find(ignored, ignored + ignored_count, triangle.face) != ignored + ignored_count)
          return true;
        const auto s =
            intersect_triangle(ray, as_dvec3(points[triangle.a]), as_dvec3(points[triangle.b]),
                               as_dvec3(points[triangle.c]));
        blocked = s && *s >= s_min && *s <= s_max;
        return !blocked;
      });
  return blocked;
}

}  // namespace ballmouse::sculpt
