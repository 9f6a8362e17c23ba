#include "host/sculpt/visibility.h"

#include "host/sculpt/cursor_ray.h"
#include "host/sculpt/face_vector_area.h"
#include "host/sculpt/ray_cast.h"

namespace ballmouse::sculpt {
namespace {

glm::dvec3 as_dvec3(const Point& p) {
  return {p[0], p[1], p[2]};
}

constexpr double kSightTolerance = 1e-6;

bool face_facing_viewer(const Point* points, const MeshAdjacency& adjacency, const ViewFrame& frame,
                        uint32_t face) {
  const uint32_t first = adjacency.face_vertices[adjacency.face_offsets[face]];
  return facing_viewer(frame, as_dvec3(points[first]),
                       as_dvec3(face_vector_area(points, adjacency, face)));
}

}  // namespace

ViewFrame view_frame(const TransformChain& chain) {
  ViewFrame frame;
  frame.model_to_clip = chain.model_to_clip();
  frame.clip_to_model = glm::inverse(frame.model_to_clip);
  frame.viewport = chain.viewport;
  const glm::dmat4 eye_to_model = glm::inverse(chain.model_to_eye());
  frame.eye = chain.projection.kind == ProjectionKind::orthographic
                  ? eye_to_model * glm::dvec4(0.0, 0.0, 1.0, 0.0)
                  : eye_to_model * glm::dvec4(0.0, 0.0, 0.0, 1.0);
  return frame;
}

bool facing_viewer(const ViewFrame& frame, const glm::dvec3& point, const glm::dvec3& normal) {
  return glm::dot(normal, glm::dvec3(frame.eye) - frame.eye.w * point) > 0.0;
}

bool in_sight(const Point* points, const SpatialIndex& index, const ViewFrame& frame,
              const glm::dvec3& point, const uint32_t* ignored, size_t ignored_count) {
  const WindowPoint window = project_to_window(frame.model_to_clip, frame.viewport, point);
  if (!(window.w > 0.0)) return false;
  Ray sight = cursor_ray(frame.clip_to_model, frame.viewport, window.position);
  sight.direction = point - sight.origin;
  return !ray_blocked(points, index, sight, 0.0, 1.0 - kSightTolerance, ignored, ignored_count);
}

bool vertex_visible(const Mesh& mesh, const MeshAdjacency& adjacency, const SpatialIndex& index,
                    const ViewFrame& frame, uint32_t vertex) {
  const Point* points = mesh.points();
  const uint32_t* faces = adjacency.vertex_faces.data() + adjacency.vertex_face_offsets[vertex];
  const size_t count =
      adjacency.vertex_face_offsets[vertex + 1] - adjacency.vertex_face_offsets[vertex];
  bool facing = count == 0;
  for (size_t k = 0; k < count && !facing; ++k)
    facing = face_facing_viewer(points, adjacency, frame, faces[k]);
  return facing && in_sight(points, index, frame, as_dvec3(points[vertex]), faces, count);
}

bool edge_visible(const Mesh& mesh, const MeshAdjacency& adjacency, const SpatialIndex& index,
                  const ViewFrame& frame, uint32_t edge) {
  const Point* points = mesh.points();
  const auto handle = mesh.edge_handle(static_cast<int>(edge));
  uint32_t faces[2];
  size_t count = 0;
  bool facing = false;
  for (int side = 0; side < 2; ++side) {
    const auto face = mesh.face_handle(mesh.halfedge_handle(handle, side));
    if (!face.is_valid()) continue;
    faces[count++] = static_cast<uint32_t>(face.idx());
    facing =
        facing || face_facing_viewer(points, adjacency, frame, static_cast<uint32_t>(face.idx()));
  }
  const auto ends = mesh.halfedge_handle(handle, 0);
  const glm::dvec3 midpoint = (as_dvec3(mesh.point(mesh.from_vertex_handle(ends))) +
                               as_dvec3(mesh.point(mesh.to_vertex_handle(ends)))) /
                              2.0;
  return facing && in_sight(points, index, frame, midpoint, faces, count);
}

bool face_visible(const Mesh& mesh, const MeshAdjacency& adjacency, const SpatialIndex& index,
                  const ViewFrame& frame, uint32_t face) {
  const Point* points = mesh.points();
  if (!face_facing_viewer(points, adjacency, frame, face)) return false;
  glm::dvec3 centroid(0.0);
  const uint32_t begin = adjacency.face_offsets[face];
  const uint32_t end = adjacency.face_offsets[face + 1];
  for (uint32_t k = begin; k < end; ++k)
    centroid += as_dvec3(points[adjacency.face_vertices[k]]);
  centroid /= static_cast<double>(end - begin);
  return in_sight(points, index, frame, centroid, &face, 1);
}

}  // namespace ballmouse::sculpt
