#include "host/sculpt/uv_sphere.h"

#include <cmath>
#include <numbers>

namespace ballmouse::sculpt {

void uv_sphere(int rings, int segments, MeshArrays& arrays) {
  arrays = MeshArrays{};
  const auto ring_count = static_cast<uint32_t>(rings);
  const auto segment_count = static_cast<uint32_t>(segments);
  arrays.points.reserve(2 + (ring_count - 1) * segment_count);
  arrays.points.emplace_back(0.0f, 1.0f, 0.0f);
  for (uint32_t ring = 1; ring < ring_count; ++ring) {
    const double theta = std::numbers::pi * ring / rings;
    for (uint32_t segment = 0; segment < segment_count; ++segment) {
      const double phi = 2.0 * std::numbers::pi * segment / segments;
      arrays.points.emplace_back(static_cast<float>(std::sin(theta) * std::cos(phi)),
                                 static_cast<float>(std::cos(theta)),
                                 static_cast<float>(-std::sin(theta) * std::sin(phi)));
    }
  }
  arrays.points.emplace_back(0.0f, -1.0f, 0.0f);

  const uint32_t south = static_cast<uint32_t>(arrays.points.size()) - 1;
  auto at = [&](uint32_t ring, uint32_t segment) {
    return 1 + (ring - 1) * segment_count + segment % segment_count;
  };
  for (uint32_t s = 0; s < segment_count; ++s)
    arrays.add_face({0, at(1, s), at(1, s + 1)});
  for (uint32_t ring = 1; ring + 1 < ring_count; ++ring)
    for (uint32_t s = 0; s < segment_count; ++s)
      arrays.add_face({at(ring, s), at(ring + 1, s), at(ring + 1, s + 1), at(ring, s + 1)});
  for (uint32_t s = 0; s < segment_count; ++s)
    arrays.add_face({at(ring_count - 1, s), south, at(ring_count - 1, s + 1)});
}

}  // namespace ballmouse::sculpt
