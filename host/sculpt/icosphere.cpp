#include "host/sculpt/icosphere.h"

#include <array>
#include <cmath>
#include <glm/glm.hpp>
#include <map>
#include <utility>

namespace ballmouse::sculpt {
namespace {

const double kGolden = (1.0 + std::sqrt(5.0)) / 2.0;

const std::array<glm::dvec3, 12> kCorners = {{
    {-1, kGolden, 0},
    {1, kGolden, 0},
    {-1, -kGolden, 0},
    {1, -kGolden, 0},
    {0, -1, kGolden},
    {0, 1, kGolden},
    {0, -1, -kGolden},
    {0, 1, -kGolden},
    {kGolden, 0, -1},
    {kGolden, 0, 1},
    {-kGolden, 0, -1},
    {-kGolden, 0, 1},
}};

// Counter-clockwise seen from outside.
constexpr std::array<std::array<uint32_t, 3>, 20> kFaces = {{
    {0, 11, 5},  {0, 5, 1},  {0, 1, 7},  {0, 7, 10}, {0, 10, 11}, {1, 5, 9}, {5, 11, 4},
    {11, 10, 2}, {10, 7, 6}, {7, 1, 8},  {3, 9, 4},  {3, 4, 2},   {3, 2, 6}, {3, 6, 8},
    {3, 8, 9},   {4, 9, 5},  {2, 4, 11}, {6, 2, 10}, {8, 6, 7},   {9, 8, 1},
}};

Point on_sphere(const glm::dvec3& p) {
  const glm::dvec3 unit = glm::normalize(p);
  return {static_cast<float>(unit.x), static_cast<float>(unit.y), static_cast<float>(unit.z)};
}

}  // namespace

void icosphere(int frequency, MeshArrays& arrays) {
  arrays = MeshArrays{};
  const auto n = static_cast<uint32_t>(frequency);
  const uint32_t per_edge = n - 1;
  const uint32_t per_face = n < 2 ? 0 : (n - 1) * (n - 2) / 2;
  arrays.points.reserve(12 + 30 * per_edge + 20 * per_face);
  for (const auto& corner : kCorners)
    arrays.points.push_back(on_sphere(corner));

  // Edges numbered in order of first use by the faces, stored from the lower corner.
  std::map<std::pair<uint32_t, uint32_t>, uint32_t> edge_ids;
  for (const auto& face : kFaces)
    for (int k = 0; k < 3; ++k) {
      const uint32_t a = face[k];
      const uint32_t b = face[(k + 1) % 3];
      const auto key = std::minmax(a, b);
      if (edge_ids.count(key) == 0) {
        edge_ids.emplace(key, static_cast<uint32_t>(edge_ids.size()));
        for (uint32_t i = 1; i < n; ++i) {
          const double t = static_cast<double>(i) / n;
          arrays.points.push_back(
              on_sphere(kCorners[key.first] * (1.0 - t) + kCorners[key.second] * t));
        }
      }
    }
  // Lattice point i steps from `from` toward `to` on their edge, 0 < i < n.
  auto edge_point = [&](uint32_t from, uint32_t to, uint32_t i) {
    const uint32_t edge = edge_ids.at(std::minmax(from, to));
    const uint32_t step = from < to ? i : n - i;
    return 12 + edge * per_edge + step - 1;
  };

  const uint32_t interior_base = 12 + 30 * per_edge;
  for (uint32_t f = 0; f < 20; ++f) {
    const auto [a, b, c] = kFaces[f];
    for (uint32_t j = 1; j + 1 < n; ++j)
      for (uint32_t i = 1; i + j < n; ++i) {
        const double u = static_cast<double>(i) / n;
        const double v = static_cast<double>(j) / n;
        arrays.points.push_back(
            on_sphere(kCorners[a] * (1.0 - u - v) + kCorners[b] * u + kCorners[c] * v));
      }
    // Lattice point (i, j) = A + i/n (B - A) + j/n (C - A).
    auto at = [&, a = a, b = b, c = c](uint32_t i, uint32_t j) -> uint32_t {
      if (i == 0 && j == 0) return a;
      if (i == n) return b;
      if (j == n) return c;
      if (j == 0) return edge_point(a, b, i);
      if (i == 0) return edge_point(a, c, j);
      if (i + j == n) return edge_point(b, c, j);
      // Interior rows j = 1 .. n-2 hold n-1-j points each.
      const uint32_t before_row = (j - 1) * (n - 1) - (j - 1) * j / 2;
      return interior_base + f * per_face + before_row + (i - 1);
    };
    for (uint32_t j = 0; j < n; ++j)
      for (uint32_t i = 0; i + j < n; ++i) {
        arrays.add_face({at(i, j), at(i + 1, j), at(i, j + 1)});
        if (i + j + 1 < n) arrays.add_face({at(i + 1, j), at(i + 1, j + 1), at(i, j + 1)});
      }
  }
}

}  // namespace ballmouse::sculpt
