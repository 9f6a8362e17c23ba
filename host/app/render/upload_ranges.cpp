#include "host/app/render/upload_ranges.h"

namespace ballmouse::app {

std::vector<VertexRange> merge_runs(const std::vector<sculpt::Deformation::Run>& runs,
                                    uint32_t max_gap) {
  std::vector<VertexRange> ranges;
  for (const sculpt::Deformation::Run& run : runs) {
    if (!ranges.empty()) {
      VertexRange& last = ranges.back();
      const uint32_t end = last.first + last.count;
      if (run.first_vertex <= end + max_gap) {
        last.count = run.first_vertex + run.count - last.first;
        continue;
      }
    }
    ranges.push_back({run.first_vertex, run.count});
  }
  return ranges;
}

}  // namespace ballmouse::app
