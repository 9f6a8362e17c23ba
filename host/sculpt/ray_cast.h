// Ray queries against the triangle tree: the nearest hit (picking) and any hit (visibility).
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>

#include "host/sculpt/cursor_ray.h"
#include "host/sculpt/spatial_index.h"

namespace ballmouse::sculpt {

struct RayHit {
  uint32_t triangle;  // index into SpatialIndex::triangles
  uint32_t face;
  double s;  // ray parameter of the hit: ray.at(s)
};

/// Moeller-Trumbore, both sides of the triangle: the ray parameter of the hit, if any.
std::optional<double> intersect_triangle(const Ray& ray, const glm::dvec3& a, const glm::dvec3& b,
                                         const glm::dvec3& c);

/// The nearest hit with s in [s_min, s_max]; on equal s the lower triangle index.
std::optional<RayHit> ray_cast(const Point* points, const SpatialIndex& index, const Ray& ray,
                               double s_min, double s_max);

/// Whether the ray hits a face other than those in ignored with s in [s_min, s_max].
///
/// @param[in] ignored        face indices, any order
/// @param[in] ignored_count  how many
bool ray_blocked(const Point* points, const SpatialIndex& index, const Ray& ray, double s_min,
                 double s_max, const uint32_t* ignored, size_t ignored_count);

}  // namespace ballmouse::sculpt
