// What every mesh reader's fuzz target checks: the reader accepts only what our writer can write
// back (text and, where the format has one, binary), and reading that back gives the same arrays,
// positions bit for bit; whatever it accepts then builds into a halfedge mesh that accounts for
// every face, with adjacency and normals, as load_mesh does.
#pragma once

#include <stddef.h>
#include <stdint.h>

#include <cmath>
#include <cstring>
#include <string>
#include <string_view>
#include <vector>

#include "host/sculpt/adjacency.h"
#include "host/sculpt/build_mesh.h"
#include "host/sculpt/encode_mesh.h"
#include "host/sculpt/mesh.h"
#include "host/sculpt/mesh_format.h"
#include "host/sculpt/update_normals.h"

namespace ballmouse::sculpt::fuzz {

using Reader = std::string (*)(std::string_view text, MeshArrays& arrays,
                               std::vector<std::string>& notices);

inline void check(bool condition) {
  if (!condition) __builtin_trap();
}

inline bool same_points(const std::vector<Point>& a, const std::vector<Point>& b) {
  return a.size() == b.size() &&
         (a.empty() || std::memcmp(a.data(), b.data(), a.size() * sizeof(Point)) == 0);
}

inline bool same_arrays(const MeshArrays& a, const MeshArrays& b) {
  return same_points(a.points, b.points) && a.face_offsets == b.face_offsets &&
         a.face_vertices == b.face_vertices;
}

inline void check_reader(const uint8_t* data, size_t size, MeshFormat format, Reader read) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  MeshArrays arrays;
  std::vector<std::string> notices;
  if (const std::string error = read(text, arrays, notices); !error.empty()) return;
  check(arrays.face_offsets.size() >= 1 && arrays.face_offsets.front() == 0);
  check(arrays.face_offsets.back() == arrays.face_vertices.size());
  for (const Point& point : arrays.points)
    check(std::isfinite(point[0]) && std::isfinite(point[1]) && std::isfinite(point[2]));

  for (const bool binary : {false, true}) {
    if (binary && format == MeshFormat::obj) continue;  // OBJ has no binary form
    const std::string written = encode_mesh(arrays, format, binary);
    MeshArrays again;
    std::vector<std::string> again_notices;
    check(read(written, again, again_notices).empty());
    check(same_arrays(arrays, again));
  }

  Mesh mesh;
  const BuildReport report = build_mesh(arrays, mesh);
  check(mesh.n_vertices() == arrays.points.size());
  check(mesh.n_faces() + report.skipped() == arrays.face_count());
  check((report.skipped() == 0) == report.describe(arrays.face_count()).empty());
  MeshAdjacency adjacency;
  build_adjacency(mesh, adjacency);
  update_normals(adjacency, mesh);
}

}  // namespace ballmouse::sculpt::fuzz
