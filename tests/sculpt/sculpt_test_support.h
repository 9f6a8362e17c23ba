// Helpers shared by the sculpt tests: meshes built from arrays, bitwise snapshots of a mesh for
// "restored bit for bit" checks, temporary directories and files.
#pragma once

#include <gtest/gtest.h>
#include <stdlib.h>

#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "host/sculpt/adjacency.h"
#include "host/sculpt/build_mesh.h"
#include "host/sculpt/mesh.h"
#include "host/sculpt/session.h"
#include "host/sculpt/session_event.h"
#include "host/sculpt/spatial_index.h"
#include "host/sculpt/update_normals.h"

namespace ballmouse::sculpt::testing {

struct TestMesh {
  Mesh mesh;
  MeshAdjacency adjacency;
  SpatialIndex index;
};

inline TestMesh make_test_mesh(const MeshArrays& arrays) {
  TestMesh result;
  const BuildReport report = build_mesh(arrays, result.mesh);
  EXPECT_EQ(report.skipped(), 0u) << report.describe(arrays.face_count());
  build_adjacency(result.mesh, result.adjacency);
  update_normals(result.adjacency, result.mesh);
  build_spatial_index(result.mesh, result.adjacency, result.index);
  return result;
}

inline uint32_t bits(float value) {
  uint32_t out;
  std::memcpy(&out, &value, sizeof out);
  return out;
}

// Everything a user can observe of a mesh, as exact bits.
struct MeshSnapshot {
  std::vector<uint32_t> points;
  std::vector<uint32_t> vertex_normals;
  std::vector<uint32_t> face_normals;
  std::vector<uint32_t> face_offsets;
  std::vector<uint32_t> face_vertices;

  bool operator==(const MeshSnapshot&) const = default;
};

inline MeshSnapshot snapshot(const Mesh& mesh) {
  MeshSnapshot s;
  for (const auto v : mesh.vertices()) {
    for (int k = 0; k < 3; ++k)
      s.points.push_back(bits(mesh.point(v)[k]));
    for (int k = 0; k < 3; ++k)
      s.vertex_normals.push_back(bits(mesh.normal(v)[k]));
  }
  s.face_offsets.push_back(0);
  for (const auto f : mesh.faces()) {
    for (int k = 0; k < 3; ++k)
      s.face_normals.push_back(bits(mesh.normal(f)[k]));
    for (const auto v : mesh.fv_range(f))
      s.face_vertices.push_back(static_cast<uint32_t>(v.idx()));
    s.face_offsets.push_back(static_cast<uint32_t>(s.face_vertices.size()));
  }
  return s;
}

// The mesh is a valid halfedge mesh: it rebuilds from its own arrays without a skipped face,
// every vertex is manifold, and no face repeats a vertex.
inline ::testing::AssertionResult mesh_is_valid(const Mesh& mesh) {
  MeshAdjacency adjacency;
  build_adjacency(mesh, adjacency);
  Mesh rebuilt;
  const BuildReport report = build_mesh(to_mesh_arrays(mesh, adjacency), rebuilt);
  if (report.skipped() > 0)
    return ::testing::AssertionFailure() << report.describe(adjacency.face_count());
  for (const auto v : mesh.vertices())
    if (!mesh.is_manifold(v)) return ::testing::AssertionFailure() << "vertex " << v.idx();
  return ::testing::AssertionSuccess();
}

class TempDir {
 public:
  TempDir() {
    std::string pattern =
        (std::filesystem::temp_directory_path() / "ballmouse-sculpt-test-XXXXXX").string();
    path_ = ::mkdtemp(pattern.data());
  }
  ~TempDir() {
    std::error_code ignored;
    std::filesystem::remove_all(path_, ignored);
  }
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;

  const std::filesystem::path& path() const { return path_; }
  std::filesystem::path operator/(const std::string& name) const { return path_ / name; }

 private:
  std::filesystem::path path_;
};

inline std::string read_file(const std::filesystem::path& path) {
  std::ifstream file(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(file), std::istreambuf_iterator<char>()};
}

inline void write_file(const std::filesystem::path& path, const std::string& contents) {
  std::ofstream file(path, std::ios::binary);
  file << contents;
}

// Applies one log line to the session; fails the test if the line does not parse.
inline ApplyResult apply_line(Session& session, const std::string& line) {
  SessionEvent event;
  const std::string error = parse_session_event(line, event);
  EXPECT_EQ(error, "") << line;
  return session.apply(event);
}

// Applies lines that must all succeed.
inline void apply_lines(Session& session, const std::vector<std::string>& lines) {
  for (const std::string& line : lines) {
    const ApplyResult result = apply_line(session, line);
    ASSERT_EQ(result.kind, ApplyResult::Kind::done) << line << ": " << result.message;
  }
}

}  // namespace ballmouse::sculpt::testing
