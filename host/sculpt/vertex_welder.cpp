#include "host/sculpt/vertex_welder.h"

#include <algorithm>
#include <bit>
#include <cstring>
#include <limits>

namespace ballmouse::sculpt {
namespace {

constexpr uint32_t kEmpty = std::numeric_limits<uint32_t>::max();

uint32_t coordinate_bits(float value) {
  if (value == 0.0f) return 0;  // -0 and +0
  uint32_t bits;
  std::memcpy(&bits, &value, sizeof bits);
  return bits;
}

size_t hash_of(const Point& p) {
  uint64_t h = coordinate_bits(p[0]) * 0x9E3779B97F4A7C15ull;
  h ^= coordinate_bits(p[1]) + 0xC2B2AE3D27D4EB4Full + (h << 6) + (h >> 2);
  h ^= coordinate_bits(p[2]) + 0x165667B19E3779F9ull + (h << 6) + (h >> 2);
  h ^= h >> 29;
  h *= 0xBF58476D1CE4E5B9ull;
  return static_cast<size_t>(h ^ (h >> 32));
}

bool same(const Point& a, const Point& b) {
  return a[0] == b[0] && a[1] == b[1] && a[2] == b[2];
}

}  // namespace

VertexWelder::VertexWelder(std::vector<Point>& points, size_t expected_vertices) : points_(points) {
  points_.reserve(expected_vertices);
  const size_t capacity = std::bit_ceil(std::max<size_t>(16, 2 * expected_vertices));
  slots_.assign(capacity, kEmpty);
  mask_ = capacity - 1;
}

uint32_t VertexWelder::vertex_at(const Point& p) {
  if (2 * (points_.size() + 1) > slots_.size()) grow();
  size_t slot = hash_of(p) & mask_;
  while (slots_[slot] != kEmpty) {
    if (same(points_[slots_[slot]], p)) return slots_[slot];
    slot = (slot + 1) & mask_;
  }
  const auto index = static_cast<uint32_t>(points_.size());
  points_.push_back(p);
  slots_[slot] = index;
  return index;
}

void VertexWelder::prefetch(const Point& p) const {
  __builtin_prefetch(&slots_[hash_of(p) & mask_]);
}

void VertexWelder::grow() {
  slots_.assign(slots_.size() * 2, kEmpty);
  mask_ = slots_.size() - 1;
  for (uint32_t index = 0; index < points_.size(); ++index) {
    size_t slot = hash_of(points_[index]) & mask_;
    while (slots_[slot] != kEmpty)
      slot = (slot + 1) & mask_;
    slots_[slot] = index;
  }
}

}  // namespace ballmouse::sculpt
