// A topology edit as a diff of the plain arrays, so that undo stores only what the edit touched:
// rows removed from the arrays before the edit and rows inserted into the arrays after it, for
// vertices and faces. Rows that survive keep their order; a changed row (a moved vertex, a face
// with a new corner) is removed and inserted at its new place. The inverse swaps the two sides.
#pragma once

#include <cstddef>
#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include "host/sculpt/mesh.h"

namespace ballmouse::sculpt {

inline constexpr uint32_t kRemoved = std::numeric_limits<uint32_t>::max();

struct FaceRows {
  std::vector<uint32_t> indices;  // ascending row indices
  std::vector<uint32_t> offsets{0};
  std::vector<uint32_t> vertices;  // in the vertex numbering of the same side of the diff

  size_t size() const { return indices.size(); }
  void add(uint32_t index, const uint32_t* face, size_t count);
};

struct MeshDiff {
  std::vector<uint32_t> removed_vertices;  // ascending indices before the edit
  std::vector<Point> removed_positions;
  std::vector<uint32_t> inserted_vertices;  // ascending indices after the edit
  std::vector<Point> inserted_positions;
  FaceRows removed_faces;   // before the edit, vertices numbered as before
  FaceRows inserted_faces;  // after the edit, vertices numbered as after

  bool empty() const;
  MeshDiff inverse() const;
  size_t bytes() const;
};

/// Where each row before the edit ends up after it (kRemoved for removed rows).
std::vector<uint32_t> surviving_rows(size_t before_count, const std::vector<uint32_t>& removed,
                                     const std::vector<uint32_t>& inserted);

/// after = before with diff applied. Fails (with a message) if the diff does not fit before, or
/// a surviving face refers to a removed vertex.
std::string apply_mesh_diff(const MeshArrays& before, const MeshDiff& diff, MeshArrays& after);

}  // namespace ballmouse::sculpt
