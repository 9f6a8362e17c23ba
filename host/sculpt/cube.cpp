#include "host/sculpt/cube.h"

#include <array>
#include <vector>

namespace ballmouse::sculpt {

void cube(int segments, MeshArrays& arrays) {
  arrays = MeshArrays{};
  const auto n = static_cast<uint32_t>(segments);
  const uint32_t side = n + 1;
  auto on_surface = [&](uint32_t i, uint32_t j, uint32_t k) {
    return i == 0 || j == 0 || k == 0 || i == n || j == n || k == n;
  };
  auto coordinate = [&](uint32_t k) { return static_cast<float>(-1.0 + 2.0 * k / segments); };

  // Lattice position to vertex index; interior lattice points are not vertices.
  std::vector<uint32_t> index(static_cast<size_t>(side) * side * side, 0);
  for (uint32_t i = 0; i <= n; ++i)
    for (uint32_t j = 0; j <= n; ++j)
      for (uint32_t k = 0; k <= n; ++k) {
        if (!on_surface(i, j, k)) continue;
        index[(static_cast<size_t>(i) * side + j) * side + k] =
            static_cast<uint32_t>(arrays.points.size());
        arrays.points.emplace_back(coordinate(i), coordinate(j), coordinate(k));
      }
  auto vertex = [&](const std::array<uint32_t, 3>& p) {
    return index[(static_cast<size_t>(p[0]) * side + p[1]) * side + p[2]];
  };

  // Each side: the fixed axis and its value, and the two axes (u, v) whose cross product points
  // outward, so that (u, v) -> (u+1, v) -> (u+1, v+1) -> (u, v+1) is counter-clockwise.
  struct Side {
    int fixed;
    bool at_max;
    int u;
    int v;
  };
  constexpr std::array<Side, 6> kSides = {{
      {0, false, 2, 1},
      {0, true, 1, 2},
      {1, false, 0, 2},
      {1, true, 2, 0},
      {2, false, 1, 0},
      {2, true, 0, 1},
  }};
  for (const Side& s : kSides)
    for (uint32_t v = 0; v < n; ++v)
      for (uint32_t u = 0; u < n; ++u) {
        auto corner = [&](uint32_t du, uint32_t dv) {
          std::array<uint32_t, 3> p{};
          p[s.fixed] = s.at_max ? n : 0;
          p[s.u] = u + du;
          p[s.v] = v + dv;
          return vertex(p);
        };
        arrays.add_face({corner(0, 0), corner(1, 0), corner(1, 1), corner(0, 1)});
      }
}

}  // namespace ballmouse::sculpt
