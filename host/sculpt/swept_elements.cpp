#include "host/sculpt/swept_elements.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

namespace ballmouse::sculpt {
namespace {

glm::dvec3 as_dvec3(const Point& p) {
  return {p[0], p[1], p[2]};
}

double cross(const glm::dvec2& o, const glm::dvec2& a, const glm::dvec2& b) {
  return (a.x - o.x) * (b.y - o.y) - (a.y - o.y) * (b.x - o.x);
}

double distance_to_segment(const glm::dvec2& a, const glm::dvec2& b) {
  const glm::dvec2 ab = b - a;
  const double length_squared = glm::dot(ab, ab);
  const double t =
      length_squared > 0.0 ? std::clamp(-glm::dot(a, ab) / length_squared, 0.0, 1.0) : 0.0;
  return glm::length(a + t * ab);
}

// Distance from the origin to the convex hull of points[0 .. count) (Andrew's monotone chain);
// hull has room for 2 count points. Reorders points.
double distance_to_hull(glm::dvec2* points, size_t count, glm::dvec2* hull) {
  std::sort(points, points + count, [](const glm::dvec2& a, const glm::dvec2& b) {
    return a.x < b.x || (a.x == b.x && a.y < b.y);
  });
  count = static_cast<size_t>(std::unique(points, points + count) - points);
  if (count == 1) return glm::length(points[0]);
  if (count == 2) return distance_to_segment(points[0], points[1]);
  size_t k = 0;
  for (size_t i = 0; i < count; ++i) {
    while (k >= 2 && cross(hull[k - 2], hull[k - 1], points[i]) <= 0.0)
      --k;
    hull[k++] = points[i];
  }
  for (size_t i = count - 1, lower = k + 1; i-- > 0;) {
    while (k >= lower && cross(hull[k - 2], hull[k - 1], points[i]) <= 0.0)
      --k;
    hull[k++] = points[i];
  }
  const size_t size = k - 1;  // counter-clockwise, the first point not repeated
  if (size < 3) return distance_to_segment(hull[0], hull[size - 1]);
  bool inside = true;
  double nearest = glm::length(hull[0]);
  const glm::dvec2 origin(0.0);
  for (size_t i = 0; i < size; ++i) {
    const glm::dvec2& a = hull[i];
    const glm::dvec2& b = hull[(i + 1) % size];
    inside = inside && cross(a, b, origin) >= 0.0;
    nearest = std::min(nearest, distance_to_segment(a, b));
  }
  return inside ? 0.0 : nearest;
}

// The cursor-relative window rectangle of a node box at one moment, or false when part of the
// box is behind the eye (then nothing can be culled).
bool relative_rectangle(const SweepMoment& moment, const Box& box, glm::dvec2& lo, glm::dvec2& hi) {
  const glm::dmat4& m = moment.frame->model_to_clip;
  const glm::dvec4 base = m * glm::dvec4(glm::dvec3(box.lo), 1.0);
  const glm::dvec3 extent = glm::dvec3(box.hi) - glm::dvec3(box.lo);
  const glm::dvec4 steps[3] = {m[0] * extent.x, m[1] * extent.y, m[2] * extent.z};
  const Viewport& viewport = moment.frame->viewport;
  lo = glm::dvec2(std::numeric_limits<double>::infinity());
  hi = -lo;
  for (int corner = 0; corner < 8; ++corner) {
    glm::dvec4 clip = base;
    for (int axis = 0; axis < 3; ++axis)
      if ((corner >> axis) & 1) clip += steps[axis];
    if (!(clip.w > 1e-12)) return false;
    const glm::dvec2 window = clip_to_window(clip, viewport).position - moment.cursor;
    lo = glm::min(lo, window);
    hi = glm::max(hi, window);
  }
  return true;
}

bool box_may_be_swept(const SweepMoment& before, const SweepMoment& after, double radius,
                      const Box& box) {
  glm::dvec2 lo_before, hi_before, lo_after, hi_after;
  if (!relative_rectangle(before, box, lo_before, hi_before) ||
      !relative_rectangle(after, box, lo_after, hi_after))
    return true;
  const glm::dvec2 lo = glm::min(lo_before, lo_after);
  const glm::dvec2 hi = glm::max(hi_before, hi_after);
  const glm::dvec2 outside = glm::max(glm::max(lo, -hi), glm::dvec2(0.0));
  return glm::length(outside) <= radius;
}

// Every item in a leaf that the disc may have swept.
template <typename Visit>
void visit_candidates(const Bvh& tree, const SweepMoment& before, const SweepMoment& after,
                      double radius, Visit visit) {
  if (tree.empty()) return;
  std::vector<uint32_t> stack{0};
  while (!stack.empty()) {
    const BvhNode& node = tree.nodes[stack.back()];
    stack.pop_back();
    if (!box_may_be_swept(before, after, radius, node.box)) continue;
    if (node.count > 0) {
      for (uint32_t k = 0; k < node.count; ++k)
        visit(tree.items[node.first + k]);
    } else {
      stack.push_back(node.first + 1);
      stack.push_back(node.first);
    }
  }
}

void sort_unique(std::vector<uint32_t>& values) {
  std::sort(values.begin(), values.end());
  values.erase(std::unique(values.begin(), values.end()), values.end());
}

}  // namespace

bool element_swept(const SweepMoment& before, const SweepMoment& after, double radius,
                   const glm::dvec3* vertices, size_t count) {
  // Points and hull on the stack for the usual small elements.
  constexpr size_t kSmall = 16;
  std::array<glm::dvec2, 6 * kSmall> small;  // 2 count points, then a hull of up to 4 count
  std::vector<glm::dvec2> large;
  glm::dvec2* relative = small.data();
  if (count > kSmall) {
    large.resize(6 * count);
    relative = large.data();
  }
  size_t n = 0;
  for (const SweepMoment* moment : {&before, &after})
    for (size_t k = 0; k < count; ++k) {
      const WindowPoint window =
          project_to_window(moment->frame->model_to_clip, moment->frame->viewport, vertices[k]);
      if (!(window.w > 0.0)) return false;
      relative[n++] = window.position - moment->cursor;
    }
  return distance_to_hull(relative, n, relative + n) <= radius;
}

void swept_elements(const Mesh& mesh, const MeshAdjacency& adjacency, const SpatialIndex& index,
                    const SweepMoment& before, const SweepMoment& after, double radius,
                    Element kind, std::vector<uint32_t>& swept) {
  swept.clear();
  const Point* points = mesh.points();
  std::vector<glm::dvec3> corners;
  if (kind == Element::vertex) {
    visit_candidates(index.vertex_tree, before, after, radius, [&](uint32_t v) {
      const glm::dvec3 p = as_dvec3(points[v]);
      if (element_swept(before, after, radius, &p, 1)) swept.push_back(v);
    });
    sort_unique(swept);
    return;
  }

  std::vector<uint32_t> faces;
  visit_candidates(index.triangle_tree, before, after, radius,
                   [&](uint32_t t) { faces.push_back(index.triangles[t].face); });
  sort_unique(faces);
  if (kind == Element::face) {
    for (const uint32_t face : faces) {
      corners.clear();
      for (uint32_t k = adjacency.face_offsets[face]; k < adjacency.face_offsets[face + 1]; ++k)
        corners.push_back(as_dvec3(points[adjacency.face_vertices[k]]));
      if (element_swept(before, after, radius, corners.data(), corners.size()))
        swept.push_back(face);
    }
    return;
  }

  std::vector<uint32_t> edges;
  for (const uint32_t face : faces)
    for (const auto halfedge : mesh.fh_range(mesh.face_handle(static_cast<int>(face))))
      edges.push_back(static_cast<uint32_t>(mesh.edge_handle(halfedge).idx()));
  sort_unique(edges);
  for (const uint32_t edge : edges) {
    const auto halfedge = mesh.halfedge_handle(mesh.edge_handle(static_cast<int>(edge)), 0);
    const glm::dvec3 ends[2] = {as_dvec3(mesh.point(mesh.from_vertex_handle(halfedge))),
                                as_dvec3(mesh.point(mesh.to_vertex_handle(halfedge)))};
    if (element_swept(before, after, radius, ends, 2)) swept.push_back(edge);
  }
}

}  // namespace ballmouse::sculpt
