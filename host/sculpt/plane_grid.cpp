#include "host/sculpt/plane_grid.h"

namespace ballmouse::sculpt {

void plane_grid(int segments, MeshArrays& arrays) {
  arrays = MeshArrays{};
  const auto n = static_cast<uint32_t>(segments);
  const uint32_t row = n + 1;
  arrays.points.reserve(static_cast<size_t>(row) * row);
  for (uint32_t j = 0; j <= n; ++j)
    for (uint32_t i = 0; i <= n; ++i)
      arrays.points.emplace_back(static_cast<float>(-1.0 + 2.0 * i / segments),
                                 static_cast<float>(-1.0 + 2.0 * j / segments), 0.0f);
  for (uint32_t j = 0; j < n; ++j)
    for (uint32_t i = 0; i < n; ++i) {
      const uint32_t a = j * row + i;
      arrays.add_face({a, a + 1, a + row + 1, a + row});
    }
}

}  // namespace ballmouse::sculpt
