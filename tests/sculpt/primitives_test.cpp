// Primitives: counts, the documented vertex order, size, winding and validity.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "host/sculpt/cube.h"
#include "host/sculpt/cylinder.h"
#include "host/sculpt/face_vector_area.h"
#include "host/sculpt/icosphere.h"
#include "host/sculpt/plane_grid.h"
#include "host/sculpt/uv_sphere.h"
#include "tests/sculpt/sculpt_test_support.h"

namespace ballmouse::sculpt {
namespace {

using testing::make_test_mesh;

void expect_point(const Point& p, double x, double y, double z) {
  EXPECT_NEAR(p[0], x, 1e-6);
  EXPECT_NEAR(p[1], y, 1e-6);
  EXPECT_NEAR(p[2], z, 1e-6);
}

// Closed, manifold, every face wound so that its normal points away from the origin.
void expect_closed_and_outward(const MeshArrays& arrays) {
  const testing::TestMesh built = make_test_mesh(arrays);
  const Mesh& mesh = built.mesh;
  EXPECT_TRUE(testing::mesh_is_valid(mesh));
  for (const auto halfedge : mesh.halfedges())
    EXPECT_FALSE(halfedge.is_boundary());
  EXPECT_EQ(static_cast<long>(mesh.n_vertices()) - static_cast<long>(mesh.n_edges()) +
                static_cast<long>(mesh.n_faces()),
            2);
  for (uint32_t face = 0; face < mesh.n_faces(); ++face) {
    const Point area = face_vector_area(mesh.points(), built.adjacency, face);
    Point centroid(0.0f, 0.0f, 0.0f);
    const uint32_t begin = built.adjacency.face_offsets[face];
    const uint32_t end = built.adjacency.face_offsets[face + 1];
    for (uint32_t k = begin; k < end; ++k)
      centroid += mesh.point(mesh.vertex_handle(built.adjacency.face_vertices[k]));
    EXPECT_GT(area | centroid, 0.0f) << "face " << face << " faces inward";
  }
}

TEST(UvSphere, CountsAndVertexOrder) {
  MeshArrays arrays;
  uv_sphere(4, 6, arrays);
  ASSERT_EQ(arrays.points.size(), 2u + 3u * 6u);
  EXPECT_EQ(arrays.face_count(), 24u);
  expect_point(arrays.points.front(), 0, 1, 0);
  expect_point(arrays.points.back(), 0, -1, 0);
  const double theta = std::numbers::pi / 4;
  const double phi = 2 * std::numbers::pi / 6;
  expect_point(arrays.points[1], std::sin(theta), std::cos(theta), 0);
  expect_point(arrays.points[2], std::sin(theta) * std::cos(phi), std::cos(theta),
               -std::sin(theta) * std::sin(phi));
  expect_point(arrays.points[7], 1, 0, 0);  // ring 2 is the equator
  EXPECT_EQ(arrays.face_size(0), 3u);       // the northern fan
  EXPECT_EQ(arrays.face_size(6), 4u);       // then quads
  for (const Point& p : arrays.points)
    EXPECT_NEAR(p.norm(), 1.0f, 1e-6f);
  expect_closed_and_outward(arrays);
}

TEST(Icosphere, CountsForLevelsAndFrequencies) {
  for (int level = 0; level <= 4; ++level) {
    MeshArrays arrays;
    icosphere(1 << level, arrays);
    const size_t power = size_t{1} << (2 * level);
    EXPECT_EQ(arrays.points.size(), 10 * power + 2) << level;
    EXPECT_EQ(arrays.face_count(), 20 * power) << level;
  }
  MeshArrays arrays;
  icosphere(3, arrays);
  EXPECT_EQ(arrays.points.size(), 92u);
  EXPECT_EQ(arrays.face_count(), 180u);
  expect_closed_and_outward(arrays);
}

TEST(Icosphere, CornersComeFirstInTheDocumentedOrder) {
  MeshArrays arrays;
  icosphere(4, arrays);
  const double golden = (1.0 + std::sqrt(5.0)) / 2.0;
  const double length = std::sqrt(1.0 + golden * golden);
  expect_point(arrays.points[0], -1 / length, golden / length, 0);
  expect_point(arrays.points[1], 1 / length, golden / length, 0);
  expect_point(arrays.points[4], 0, -1 / length, golden / length);
  expect_point(arrays.points[11], -golden / length, 0, 1 / length);
  // The first edge interior point lies between corners 0 and 11 (first face, first edge),
  // a quarter of the way from corner 0.
  const Point& a = arrays.points[0];
  const Point& b = arrays.points[11];
  const Point flat = a * 0.75f + b * 0.25f;
  const Point expected = flat / flat.norm();
  expect_point(arrays.points[12], expected[0], expected[1], expected[2]);
  for (const Point& p : arrays.points)
    EXPECT_NEAR(p.norm(), 1.0f, 1e-6f);
  expect_closed_and_outward(arrays);
}

TEST(Icosphere, MillionsOfVerticesAreCheapToGenerate) {
  MeshArrays arrays;
  icosphere(1 << 8, arrays);
  EXPECT_EQ(arrays.points.size(), 655362u);
  EXPECT_EQ(arrays.face_count(), 1310720u);
}

TEST(Cylinder, CountsAndVertexOrder) {
  MeshArrays arrays;
  cylinder(8, 2, arrays);
  ASSERT_EQ(arrays.points.size(), 3u * 8u + 2u);
  EXPECT_EQ(arrays.face_count(), 8u * 2u + 16u);
  expect_point(arrays.points[0], 1, 1, 0);
  expect_point(arrays.points[2], 0, 1, -1);
  expect_point(arrays.points[8], 1, 0, 0);
  expect_point(arrays.points[16], 1, -1, 0);
  expect_point(arrays.points[24], 0, 1, 0);
  expect_point(arrays.points[25], 0, -1, 0);
  expect_closed_and_outward(arrays);
}

TEST(Cube, CountsAndVertexOrder) {
  MeshArrays arrays;
  cube(2, arrays);
  ASSERT_EQ(arrays.points.size(), 26u);
  EXPECT_EQ(arrays.face_count(), 24u);
  expect_point(arrays.points[0], -1, -1, -1);
  expect_point(arrays.points[1], -1, -1, 0);
  expect_point(arrays.points[3], -1, 0, -1);
  expect_point(arrays.points.back(), 1, 1, 1);
  for (const Point& p : arrays.points)
    EXPECT_FLOAT_EQ(std::max({std::fabs(p[0]), std::fabs(p[1]), std::fabs(p[2])}), 1.0f);
  expect_closed_and_outward(arrays);
}

TEST(PlaneGrid, CountsOrderAndFacing) {
  MeshArrays arrays;
  plane_grid(2, arrays);
  ASSERT_EQ(arrays.points.size(), 9u);
  ASSERT_EQ(arrays.face_count(), 4u);
  expect_point(arrays.points[0], -1, -1, 0);
  expect_point(arrays.points[2], 1, -1, 0);
  expect_point(arrays.points[4], 0, 0, 0);
  expect_point(arrays.points[8], 1, 1, 0);
  const testing::TestMesh built = make_test_mesh(arrays);
  EXPECT_TRUE(testing::mesh_is_valid(built.mesh));
  for (const auto face : built.mesh.faces())
    expect_point(built.mesh.normal(face), 0, 0, 1);
}

TEST(Primitives, AreDeterministic) {
  MeshArrays first;
  MeshArrays second;
  uv_sphere(9, 13, first);
  uv_sphere(9, 13, second);
  EXPECT_EQ(first.face_vertices, second.face_vertices);
  ASSERT_EQ(first.points.size(), second.points.size());
  for (size_t i = 0; i < first.points.size(); ++i)
    for (int k = 0; k < 3; ++k)
      EXPECT_EQ(testing::bits(first.points[i][k]), testing::bits(second.points[i][k]));
}

}  // namespace
}  // namespace ballmouse::sculpt
