// Joins the corners of a triangle soup (STL) into shared vertices: corners with exactly the same
// coordinates become one vertex, numbered in order of first appearance.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "host/sculpt/mesh.h"

namespace ballmouse::sculpt {

class VertexWelder {
 public:
  // points receives each distinct position once.
  VertexWelder(std::vector<Point>& points, size_t expected_vertices);

  // The vertex at p (-0 and +0 are the same coordinate), added if it is new.
  uint32_t vertex_at(const Point& p);

  // Starts loading p's first hash slot, for a vertex_at(p) a little later.
  void prefetch(const Point& p) const;

 private:
  void grow();

  std::vector<Point>& points_;
  std::vector<uint32_t> slots_;  // open addressing, linear probing; kEmpty or a vertex index
  size_t mask_ = 0;
};

}  // namespace ballmouse::sculpt
