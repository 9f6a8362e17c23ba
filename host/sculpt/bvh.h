// A bounding volume hierarchy in model coordinates. Motion of the ball changes only N, which
// leaves model-space bounds valid, so one tree serves every frame (docs/sculpting.md §6); a
// deformation only needs a refit, a topology edit a rebuild.
#pragma once

#include <cstdint>
#include <glm/glm.hpp>
#include <vector>

namespace ballmouse::sculpt {

struct Box {
  glm::vec3 lo{0.0f};
  glm::vec3 hi{0.0f};
};

struct BvhNode {
  Box box;
  uint32_t first = 0;  // leaf: first position in Bvh::items; inner: left child (right = first + 1)
  uint32_t count = 0;  // leaf: number of items (at least 1); inner: 0
};

struct Bvh {
  std::vector<BvhNode> nodes;   // nodes[0] is the root; children come after their parent
  std::vector<uint32_t> items;  // item ids in leaf order

  bool empty() const { return nodes.empty(); }
};

/// The items sorted along the Morton curve of their box centres and split in halves down to
/// leaves of at most four; deterministic for the same boxes.
///
/// @param[in] boxes  one box per item; the item id is the index
/// @param[out] bvh   the tree
void build_bvh(const std::vector<Box>& boxes, Bvh& bvh);

/// Recomputes every node's box, bottom up, from box_of(item) for the items' current bounds.
template <typename BoxOf>
void refit_bvh(BoxOf box_of, Bvh& bvh) {
  for (size_t n = bvh.nodes.size(); n-- > 0;) {
    BvhNode& node = bvh.nodes[n];
    if (node.count > 0) {
      node.box = box_of(bvh.items[node.first]);
      for (uint32_t k = 1; k < node.count; ++k) {
        const Box box = box_of(bvh.items[node.first + k]);
        node.box.lo = glm::min(node.box.lo, box.lo);
        node.box.hi = glm::max(node.box.hi, box.hi);
      }
    } else {
      const Box& left = bvh.nodes[node.first].box;
      const Box& right = bvh.nodes[node.first + 1].box;
      node.box = {glm::min(left.lo, right.lo), glm::max(left.hi, right.hi)};
    }
  }
}

}  // namespace ballmouse::sculpt
