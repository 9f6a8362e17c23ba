#include "axis_map.h"

namespace ballmouse {

void apply_axis_map(const AxisMap& map, const int16_t raw[kAxisCount],
                    int16_t canonical[kAxisCount]) {
  for (int i = 0; i < kAxisCount; ++i) {
    const int16_t value = map.source[i] < kAxisCount ? raw[map.source[i]] : int16_t{0};
    canonical[i] = map.sign[i] < 0 ? saturating_negate(value) : value;
  }
}

}  // namespace ballmouse
