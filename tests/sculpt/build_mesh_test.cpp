// build_mesh links manifold input in one pass: the result must be the halfedge structure that
// OpenMesh's add_face builds face by face, and non-manifold input must fare as add_face decides.
#include "host/sculpt/build_mesh.h"

#include <gtest/gtest.h>

#include "host/sculpt/cube.h"
#include "host/sculpt/cylinder.h"
#include "host/sculpt/icosphere.h"
#include "host/sculpt/plane_grid.h"
#include "host/sculpt/uv_sphere.h"
#include "tests/sculpt/sculpt_test_support.h"

namespace ballmouse::sculpt {
namespace {

Mesh built_face_by_face(const MeshArrays& arrays) {
  Mesh mesh;
  for (const Point& p : arrays.points)
    mesh.add_vertex(p);
  std::vector<Mesh::VertexHandle> face;
  for (size_t f = 0; f < arrays.face_count(); ++f) {
    face.clear();
    for (size_t k = 0; k < arrays.face_size(f); ++k)
      face.emplace_back(static_cast<int>(arrays.face_begin(f)[k]));
    mesh.add_face(face);
  }
  return mesh;
}

void expect_same_structure(const MeshArrays& arrays) {
  Mesh fast;
  const BuildReport report = build_mesh(arrays, fast);
  EXPECT_EQ(report.skipped(), 0u);
  const Mesh reference = built_face_by_face(arrays);
  ASSERT_EQ(fast.n_vertices(), reference.n_vertices());
  ASSERT_EQ(fast.n_edges(), reference.n_edges());
  ASSERT_EQ(fast.n_faces(), reference.n_faces());
  for (const auto h : reference.halfedges()) {
    const auto mine = fast.halfedge_handle(h.idx());
    EXPECT_EQ(fast.to_vertex_handle(mine), reference.to_vertex_handle(h)) << h.idx();
    EXPECT_EQ(fast.next_halfedge_handle(mine), reference.next_halfedge_handle(h)) << h.idx();
    EXPECT_EQ(fast.prev_halfedge_handle(mine), reference.prev_halfedge_handle(h)) << h.idx();
    EXPECT_EQ(fast.face_handle(mine), reference.face_handle(h)) << h.idx();
  }
  for (const auto f : reference.faces())
    EXPECT_EQ(fast.halfedge_handle(fast.face_handle(f.idx())), reference.halfedge_handle(f));
  for (const auto v : reference.vertices()) {
    const auto out = fast.halfedge_handle(fast.vertex_handle(v.idx()));
    EXPECT_EQ(out.is_valid(), reference.halfedge_handle(v).is_valid());
    if (reference.is_boundary(v)) {
      EXPECT_EQ(out, reference.halfedge_handle(v));
    } else if (out.is_valid()) {
      EXPECT_EQ(fast.from_vertex_handle(out), v);
    }
  }
  EXPECT_TRUE(testing::mesh_is_valid(fast));
}

TEST(BuildMesh, LinksClosedPrimitivesLikeAddFace) {
  MeshArrays arrays;
  uv_sphere(7, 9, arrays);
  expect_same_structure(arrays);
  icosphere(5, arrays);
  expect_same_structure(arrays);
  cylinder(6, 3, arrays);
  expect_same_structure(arrays);
  cube(3, arrays);
  expect_same_structure(arrays);
}

TEST(BuildMesh, LinksBoundariesHolesAndLoneVerticesLikeAddFace) {
  MeshArrays grid;
  plane_grid(4, grid);
  expect_same_structure(grid);
  // A hole in the middle, and a vertex without faces.
  MeshArrays holed;
  holed.points = grid.points;
  holed.points.emplace_back(3.0f, 3.0f, 3.0f);
  for (size_t f = 0; f < grid.face_count(); ++f)
    if (f != 5 && f != 6) holed.add_face(grid.face_begin(f), grid.face_size(f));
  expect_same_structure(holed);
  // An open tube: two boundary loops.
  MeshArrays cylinder_arrays;
  cylinder(8, 2, cylinder_arrays);
  MeshArrays tube;
  tube.points = cylinder_arrays.points;
  for (size_t f = 0; f < 16; ++f)
    tube.add_face(cylinder_arrays.face_begin(f), 4);
  expect_same_structure(tube);
}

TEST(BuildMesh, NonManifoldInputIsLeftToAddFace) {
  // Two triangles meeting at one vertex, and a third on an edge that already has two faces.
  MeshArrays arrays;
  arrays.points = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {-1, 0, 0}, {0, -1, 0}, {0.5f, 0.5f, 1}};
  arrays.add_face({0, 1, 2});
  arrays.add_face({0, 3, 4});
  arrays.add_face({1, 0, 5});
  arrays.add_face({0, 1, 5});
  Mesh mesh;
  const BuildReport report = build_mesh(arrays, mesh);
  const Mesh reference = built_face_by_face(arrays);
  EXPECT_EQ(report.faces_non_manifold, 1u);
  EXPECT_EQ(mesh.n_faces(), reference.n_faces());
  EXPECT_EQ(testing::snapshot(mesh).face_vertices, testing::snapshot(reference).face_vertices);
}

}  // namespace
}  // namespace ballmouse::sculpt
