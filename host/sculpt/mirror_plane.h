// Mirror symmetry across a plane in model coordinates.
#pragma once

#include <cstdint>
#include <glm/glm.hpp>
#include <optional>
#include <vector>

#include "host/sculpt/mesh.h"
#include "host/sculpt/spatial_index.h"

namespace ballmouse::sculpt {

// The points x with dot(normal, x) = offset; normal has unit length.
struct MirrorPlane {
  glm::dvec3 normal{1.0, 0.0, 0.0};
  double offset = 0.0;

  double signed_distance(const glm::dvec3& x) const { return glm::dot(normal, x) - offset; }
  glm::dvec3 reflect_point(const glm::dvec3& x) const {
    return x - 2.0 * signed_distance(x) * normal;
  }
  glm::dvec3 reflect_direction(const glm::dvec3& d) const {
    return d - 2.0 * glm::dot(normal, d) * normal;
  }
};

/// How close two positions must be to count as mirror images, and a vertex to lie on the
/// plane: a hundred-thousandth of the mesh's bounding-box diagonal.
double mirror_tolerance(const SpatialIndex& index);

/// The vertex at the mirror image of vertex (the nearest within tolerance), if any; a vertex on
/// the plane is its own image.
std::optional<uint32_t> mirror_partner(const Point* points, const SpatialIndex& index,
                                       const MirrorPlane& plane, double tolerance, uint32_t vertex);

}  // namespace ballmouse::sculpt
