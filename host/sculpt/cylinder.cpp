#include "host/sculpt/cylinder.h"

#include <cmath>
#include <numbers>

namespace ballmouse::sculpt {

void cylinder(int segments, int rings, MeshArrays& arrays) {
  arrays = MeshArrays{};
  const auto segment_count = static_cast<uint32_t>(segments);
  const auto ring_count = static_cast<uint32_t>(rings);
  arrays.points.reserve((ring_count + 1) * segment_count + 2);
  for (uint32_t ring = 0; ring <= ring_count; ++ring) {
    const double y = 1.0 - 2.0 * ring / rings;
    for (uint32_t segment = 0; segment < segment_count; ++segment) {
      const double phi = 2.0 * std::numbers::pi * segment / segments;
      arrays.points.emplace_back(static_cast<float>(std::cos(phi)), static_cast<float>(y),
                                 static_cast<float>(-std::sin(phi)));
    }
  }
  const auto top = static_cast<uint32_t>(arrays.points.size());
  arrays.points.emplace_back(0.0f, 1.0f, 0.0f);
  const uint32_t bottom = top + 1;
  arrays.points.emplace_back(0.0f, -1.0f, 0.0f);

  auto at = [&](uint32_t ring, uint32_t segment) {
    return ring * segment_count + segment % segment_count;
  };
  for (uint32_t ring = 0; ring < ring_count; ++ring)
    for (uint32_t s = 0; s < segment_count; ++s)
      arrays.add_face({at(ring, s), at(ring + 1, s), at(ring + 1, s + 1), at(ring, s + 1)});
  for (uint32_t s = 0; s < segment_count; ++s)
    arrays.add_face({top, at(0, s), at(0, s + 1)});
  for (uint32_t s = 0; s < segment_count; ++s)
    arrays.add_face({bottom, at(ring_count, s + 1), at(ring_count, s)});
}

}  // namespace ballmouse::sculpt
