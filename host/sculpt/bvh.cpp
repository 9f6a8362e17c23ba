#include "host/sculpt/bvh.h"

#include <algorithm>
#include <array>

namespace ballmouse::sculpt {
namespace {

constexpr uint32_t kLeafSize = 4;

// Spreads the low 10 bits of v so that two zero bits separate each.
uint32_t spread_bits(uint32_t v) {
  v = (v | (v << 16)) & 0x030000FFu;
  v = (v | (v << 8)) & 0x0300F00Fu;
  v = (v | (v << 4)) & 0x030C30C3u;
  v = (v | (v << 2)) & 0x09249249u;
  return v;
}

// Items in order along the Morton (Z-order) curve of their box centres; a stable radix sort, so
// items with the same code keep their id order.
std::vector<uint32_t> morton_order(const std::vector<Box>& boxes) {
  glm::vec3 lo = (boxes[0].lo + boxes[0].hi) * 0.5f;
  glm::vec3 hi = lo;
  for (const Box& box : boxes) {
    const glm::vec3 centre = (box.lo + box.hi) * 0.5f;
    lo = glm::min(lo, centre);
    hi = glm::max(hi, centre);
  }
  const glm::vec3 extent = glm::max(hi - lo, glm::vec3(1e-30f));
  std::vector<uint32_t> codes(boxes.size());
  for (size_t i = 0; i < boxes.size(); ++i) {
    const glm::vec3 unit = ((boxes[i].lo + boxes[i].hi) * 0.5f - lo) / extent;
    const glm::uvec3 cell =
        glm::uvec3(glm::clamp(unit * 1024.0f, glm::vec3(0.0f), glm::vec3(1023.0f)));
    codes[i] = (spread_bits(cell.x) << 2) | (spread_bits(cell.y) << 1) | spread_bits(cell.z);
  }
  std::vector<uint32_t> order(boxes.size());
  std::vector<uint32_t> sorted(boxes.size());
  for (uint32_t i = 0; i < order.size(); ++i)
    order[i] = i;
  for (int shift = 0; shift < 32; shift += 8) {
    std::array<size_t, 257> start{};
    for (const uint32_t item : order)
      ++start[((codes[item] >> shift) & 0xFFu) + 1];
    for (size_t bucket = 0; bucket < 256; ++bucket)
      start[bucket + 1] += start[bucket];
    for (const uint32_t item : order)
      sorted[start[(codes[item] >> shift) & 0xFFu]++] = item;
    order.swap(sorted);
  }
  return order;
}

}  // namespace

void build_bvh(const std::vector<Box>& boxes, Bvh& bvh) {
  bvh.nodes.clear();
  bvh.items.clear();
  if (boxes.empty()) return;
  bvh.items = morton_order(boxes);

  // Each node halves its range of the curve, down to leaves of at most kLeafSize items.
  struct Range {
    uint32_t node;
    uint32_t begin;
    uint32_t end;
  };
  bvh.nodes.reserve(2 * boxes.size() / kLeafSize + 2);
  bvh.nodes.emplace_back();
  std::vector<Range> pending{{0, 0, static_cast<uint32_t>(boxes.size())}};
  while (!pending.empty()) {
    const Range range = pending.back();
    pending.pop_back();
    if (range.end - range.begin <= kLeafSize) {
      bvh.nodes[range.node].first = range.begin;
      bvh.nodes[range.node].count = range.end - range.begin;
      continue;
    }
    const uint32_t middle = range.begin + (range.end - range.begin) / 2;
    const auto left = static_cast<uint32_t>(bvh.nodes.size());
    bvh.nodes.emplace_back();
    bvh.nodes.emplace_back();
    bvh.nodes[range.node].first = left;
    bvh.nodes[range.node].count = 0;
    pending.push_back({left + 1, middle, range.end});
    pending.push_back({left, range.begin, middle});
  }
  refit_bvh([&](uint32_t item) { return boxes[item]; }, bvh);
}

}  // namespace ballmouse::sculpt
