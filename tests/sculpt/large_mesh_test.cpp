// The parts that make steps on large meshes fast: loops split across cores, normals of the whole
// mesh computed once per face, and the picking trees refitted instead of rebuilt. Each must give
// the same bits as the plain computation, on meshes large enough to be split.
#include <gtest/gtest.h>

#include <cmath>
#include <numeric>

#include "host/sculpt/deformation.h"
#include "host/sculpt/falloff.h"
#include "host/sculpt/icosphere.h"
#include "host/sculpt/parallel_for.h"
#include "host/sculpt/pick.h"
#include "tests/sculpt/sculpt_test_support.h"

namespace ballmouse::sculpt {
namespace {

using testing::make_test_mesh;
using testing::snapshot;
using testing::TestMesh;

constexpr int kFrequency = 80;  // 64,002 vertices: more than one part per loop

TestMesh sphere() {
  MeshArrays arrays;
  icosphere(kFrequency, arrays);
  return make_test_mesh(arrays);
}

// Every vertex pushed out by a bump that depends on where it is.
void bump_every_vertex(Mesh& mesh) {
  for (const auto v : mesh.vertices()) {
    Point& p = mesh.point(v);
    p *= 1.0f + 0.1f * std::sin(7.0f * p[0]) * std::cos(5.0f * p[1]);
  }
}

TEST(ParallelFor, CoversEveryItemOnceInOrderedParts) {
  const size_t count = 10 * kMinItemsPerThread + 7;
  std::vector<int> visits(count, 0);
  std::vector<std::pair<size_t, size_t>> parts(parallel_part_count(count));
  parallel_parts(count, [&](size_t part, size_t begin, size_t end) {
    parts[part] = {begin, end};
    for (size_t k = begin; k < end; ++k)
      ++visits[k];
  });
  EXPECT_EQ(std::count(visits.begin(), visits.end(), 1), static_cast<long>(count));
  EXPECT_EQ(parts.front().first, 0u);
  EXPECT_EQ(parts.back().second, count);
  for (size_t part = 1; part < parts.size(); ++part)
    EXPECT_EQ(parts[part].first, parts[part - 1].second);
}

TEST(ParallelFor, FewItemsStayOnTheCallingThread) {
  EXPECT_EQ(parallel_part_count(kMinItemsPerThread - 1), 1u);
  EXPECT_EQ(parallel_part_count(0), 1u);
}

TEST(LargeMeshNormals, EveryVertexMovedGivesTheBitsOfEachRegionRecomputed) {
  TestMesh whole = sphere();
  bump_every_vertex(whole.mesh);
  TestMesh by_region = whole;
  std::vector<uint32_t> every_vertex(whole.mesh.n_vertices());
  std::iota(every_vertex.begin(), every_vertex.end(), 0u);
  update_normals(whole.adjacency, every_vertex, whole.mesh);  // all at once
  // Descending: not recognised as the whole mesh, so recomputed region by region.
  std::vector<uint32_t> descending(every_vertex.rbegin(), every_vertex.rend());
  update_normals(by_region.adjacency, descending, by_region.mesh);
  EXPECT_TRUE(snapshot(whole.mesh) == snapshot(by_region.mesh));
  EXPECT_EQ(normal_region(whole.adjacency, every_vertex), every_vertex);
}

TEST(LargeMeshNormals, ARegionGivesTheBitsOfTheWholeMeshRecomputed) {
  TestMesh region = sphere();
  std::vector<uint32_t> moved;
  for (const auto v : region.mesh.vertices()) {
    if (region.mesh.point(v)[2] < 0.3f) continue;
    region.mesh.point(v) *= 1.2f;
    moved.push_back(static_cast<uint32_t>(v.idx()));
  }
  ASSERT_FALSE(moved.empty());
  TestMesh whole = region;
  update_normals(region.adjacency, moved, region.mesh);
  update_normals(whole.adjacency, whole.mesh);
  EXPECT_TRUE(snapshot(region.mesh) == snapshot(whole.mesh));
}

TEST(LargeMeshDeformation, WeightsOfEveryVertexFollowTheFormula) {
  const TestMesh scene = sphere();
  std::vector<uint32_t> everything(scene.mesh.n_vertices());
  std::iota(everything.begin(), everything.end(), 0u);
  const uint32_t apex = 17;
  const Deformation deformation = begin_deformation(
      scene.mesh, scene.adjacency, scene.index, everything, apex, Falloff::smooth, std::nullopt);
  const Point* points = scene.mesh.points();
  auto at = [&](uint32_t v) { return glm::dvec3(points[v][0], points[v][1], points[v][2]); };
  auto distance = [&](uint32_t v) { return glm::length(at(v) - at(apex)); };
  double r_max = 0.0;
  for (const uint32_t v : everything)
    r_max = std::max(r_max, distance(v));
  size_t checked = 0;
  for (size_t k = 0; k < deformation.moved.size(); ++k) {
    const uint32_t v = deformation.moved[k];
    ASSERT_EQ(deformation.weight[k],
              static_cast<float>(falloff_weight(Falloff::smooth, distance(v) / r_max)))
        << "vertex " << v;
    ++checked;
  }
  // Only the farthest vertices have weight 0 and stay out.
  EXPECT_GT(checked, everything.size() - 10);
  EXPECT_EQ(deformation.shaded, everything);
}

TEST(LargeMeshPicking, ARefittedIndexPicksAsARebuiltOne) {
  TestMesh refitted = sphere();
  bump_every_vertex(refitted.mesh);
  update_normals(refitted.adjacency, refitted.mesh);
  refit_spatial_index(refitted.mesh, refitted.index);
  SpatialIndex rebuilt;
  build_spatial_index(refitted.mesh, refitted.adjacency, rebuilt);
  const TransformChain chain = default_transform_chain(Viewport{800, 600});
  int hits = 0;
  for (int k = 0; k < 40; ++k) {
    const double angle = 0.5 * k;
    const glm::dvec2 cursor(400.0 + 8.0 * k * std::cos(angle), 300.0 + 6.0 * k * std::sin(angle));
    const Pick a = pick(refitted.mesh, refitted.adjacency, refitted.index, chain, cursor, 8.0);
    const Pick b = pick(refitted.mesh, refitted.adjacency, rebuilt, chain, cursor, 8.0);
    EXPECT_EQ(a.face, b.face) << "cursor " << k;
    EXPECT_EQ(a.vertex, b.vertex) << "cursor " << k;
    EXPECT_EQ(a.point, b.point) << "cursor " << k;
    hits += a.face ? 1 : 0;
  }
  EXPECT_GT(hits, 10);
}

}  // namespace
}  // namespace ballmouse::sculpt
