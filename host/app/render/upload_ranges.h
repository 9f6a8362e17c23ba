// Which vertex ranges a partial upload sends: a deformation's runs of consecutive vertices,
// merged where the gap between two is small, since one larger glBufferSubData costs less than
// many small ones (docs/sculpting.md §7).
#pragma once

#include <cstdint>
#include <vector>

#include "host/sculpt/deformation.h"

namespace ballmouse::app {

struct VertexRange {
  uint32_t first = 0;
  uint32_t count = 0;

  bool operator==(const VertexRange&) const = default;
};

/// The runs (ascending, disjoint) as ranges, two merged when at most max_gap vertices lie
/// between them.
std::vector<VertexRange> merge_runs(const std::vector<sculpt::Deformation::Run>& runs,
                                    uint32_t max_gap);

}  // namespace ballmouse::app
