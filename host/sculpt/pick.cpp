#include "host/sculpt/pick.h"

#include <algorithm>
#include <limits>

#include "host/sculpt/cursor_ray.h"
#include "host/sculpt/ray_cast.h"
#include "host/sculpt/swept_elements.h"
#include "host/sculpt/visibility.h"

namespace ballmouse::sculpt {
namespace {

glm::dvec3 as_dvec3(const Point& p) {
  return {p[0], p[1], p[2]};
}

double distance_to_segment(const glm::dvec2& p, const glm::dvec2& a, const glm::dvec2& b) {
  const glm::dvec2 ab = b - a;
  const double length_squared = glm::dot(ab, ab);
  const double t =
      length_squared > 0.0 ? std::clamp(glm::dot(p - a, ab) / length_squared, 0.0, 1.0) : 0.0;
  return glm::length(a + t * ab - p);
}

}  // namespace

Pick pick(const Mesh& mesh, const MeshAdjacency& adjacency, const SpatialIndex& index,
          const TransformChain& chain, const glm::dvec2& cursor, double vertex_radius) {
  const ViewFrame frame = view_frame(chain);
  const Point* points = mesh.points();
  const Ray ray = cursor_ray(frame.clip_to_model, frame.viewport, cursor);
  Pick result;
  const auto hit = ray_cast(points, index, ray, 0.0, 1.0);
  if (!hit) {
    const SweepMoment moment{&frame, cursor};
    std::vector<uint32_t> near_cursor;
    swept_elements(mesh, adjacency, index, moment, moment, vertex_radius, Element::vertex,
                   near_cursor);
    double best = std::numeric_limits<double>::infinity();
    for (const uint32_t v : near_cursor) {
      const double distance = glm::length(
          project_to_window(frame.model_to_clip, frame.viewport, as_dvec3(points[v])).position -
          cursor);
      if (distance < best && vertex_visible(mesh, adjacency, index, frame, v)) {
        best = distance;
        result.vertex = v;
      }
    }
    return result;
  }

  result.face = hit->face;
  result.s = hit->s;
  result.point = ray.at(hit->s);
  const uint32_t begin = adjacency.face_offsets[hit->face];
  const uint32_t count = adjacency.face_offsets[hit->face + 1] - begin;
  double nearest_corner = std::numeric_limits<double>::infinity();
  double nearest_side = std::numeric_limits<double>::infinity();
  for (uint32_t k = 0; k < count; ++k) {
    const uint32_t a = adjacency.face_vertices[begin + k];
    const uint32_t b = adjacency.face_vertices[begin + (k + 1) % count];
    const glm::dvec2 wa =
        project_to_window(frame.model_to_clip, frame.viewport, as_dvec3(points[a])).position;
    const glm::dvec2 wb =
        project_to_window(frame.model_to_clip, frame.viewport, as_dvec3(points[b])).position;
    if (const double d = glm::length(wa - cursor); d < nearest_corner) {
      nearest_corner = d;
      result.vertex = a;
    }
    if (const double d = distance_to_segment(cursor, wa, wb); d < nearest_side) {
      nearest_side = d;
      const auto halfedge = mesh.find_halfedge(mesh.vertex_handle(a), mesh.vertex_handle(b));
      result.edge = static_cast<uint32_t>(mesh.edge_handle(halfedge).idx());
    }
  }
  return result;
}

}  // namespace ballmouse::sculpt
