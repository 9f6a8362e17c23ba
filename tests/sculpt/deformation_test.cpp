// Local deformation (docs/sculpting.md §1.5): t_i = p_i + f(r_i) A on known meshes, A = 0
// restoring the mesh bit for bit, the normals that follow, mirror symmetry, and the deformation as
// one undoable step of a session.
#include "host/sculpt/deformation.h"

#include <gtest/gtest.h>

#include <cmath>

#include "host/sculpt/icosphere.h"
#include "host/sculpt/plane_grid.h"
#include "host/sculpt/uv_sphere.h"
#include "tests/sculpt/sculpt_test_support.h"

namespace ballmouse::sculpt {
namespace {

using testing::apply_line;
using testing::apply_lines;
using testing::make_test_mesh;
using testing::snapshot;

glm::dvec3 position(const Mesh& mesh, uint32_t v) {
  const Point& p = mesh.point(mesh.vertex_handle(static_cast<int>(v)));
  return {p[0], p[1], p[2]};
}

// plane_grid(4): spacing 0.5; the nine vertices with |x|, |y| <= 0.5 around vertex 12 = (0, 0).
const std::vector<uint32_t> kMiddle = {6, 7, 8, 11, 12, 13, 16, 17, 18};

TEST(Deformation, LinearFalloffOnAGridByHand) {
  MeshArrays arrays;
  plane_grid(4, arrays);
  testing::TestMesh grid = make_test_mesh(arrays);
  const testing::MeshSnapshot rest = snapshot(grid.mesh);
  Deformation deformation =
      begin_deformation(grid.mesh, grid.adjacency, grid.index, kMiddle, 12, Falloff::linear, {});
  const glm::dvec3 a(0.1, -0.2, 0.3);
  set_deformation_offset(a, deformation, grid.mesh);

  // r_max is the corner distance sqrt(0.5): the edge midpoints get 1 - 0.5 / sqrt(0.5) and the
  // corners 0, so they do not move at all.
  const double side = 1.0 - 0.5 / std::sqrt(0.5);
  const glm::dvec3 apex = position(grid.mesh, 12);
  EXPECT_NEAR(glm::length(apex - a), 0.0, 1e-7);
  for (const uint32_t v : {7u, 11u, 13u, 17u})
    EXPECT_NEAR(glm::length(position(grid.mesh, v) -
                            (glm::dvec3(arrays.points[v][0], arrays.points[v][1], 0.0) + side * a)),
                0.0, 1e-7)
        << v;
  EXPECT_EQ(deformation.moved, (std::vector<uint32_t>{7, 11, 12, 13, 17}));
  const testing::MeshSnapshot now = snapshot(grid.mesh);
  for (const uint32_t v : {6u, 8u, 16u, 18u, 0u, 24u, 2u})
    for (int k = 0; k < 3; ++k)
      EXPECT_EQ(now.points[3 * v + k], rest.points[3 * v + k]) << v;
}

TEST(Deformation, EveryFalloffFollowsTheFormula) {
  MeshArrays arrays;
  plane_grid(6, arrays);
  const std::vector<uint32_t> selection = {8, 9, 10, 15, 16, 17, 22, 23, 24, 25, 29, 30, 31};
  const uint32_t apex = 16;
  for (const Falloff falloff : kFalloffs) {
    testing::TestMesh grid = make_test_mesh(arrays);
    Deformation deformation =
        begin_deformation(grid.mesh, grid.adjacency, grid.index, selection, apex, falloff, {});
    const glm::dvec3 a(-0.05, 0.4, 0.25);
    set_deformation_offset(a, deformation, grid.mesh);
    const glm::dvec3 p_a(arrays.points[apex][0], arrays.points[apex][1], arrays.points[apex][2]);
    double r_max = 0.0;
    for (const uint32_t v : selection)
      r_max = std::max(r_max, glm::length(glm::dvec3(arrays.points[v][0], arrays.points[v][1],
                                                     arrays.points[v][2]) -
                                          p_a));
    for (const uint32_t v : selection) {
      const glm::dvec3 p(arrays.points[v][0], arrays.points[v][1], arrays.points[v][2]);
      const glm::dvec3 expected = p + falloff_weight(falloff, glm::length(p - p_a) / r_max) * a;
      EXPECT_NEAR(glm::length(position(grid.mesh, v) - expected), 0.0, 1e-6)
          << falloff_name(falloff) << " vertex " << v;
    }
  }
}

TEST(Deformation, ZeroOffsetRestoresTheMeshBitForBit) {
  MeshArrays arrays;
  icosphere(8, arrays);
  testing::TestMesh sphere = make_test_mesh(arrays);
  const testing::MeshSnapshot rest = snapshot(sphere.mesh);
  std::vector<uint32_t> selection;
  for (uint32_t v = 0; v < arrays.points.size(); ++v)
    if (arrays.points[v][1] > 0.2f) selection.push_back(v);
  Deformation deformation = begin_deformation(sphere.mesh, sphere.adjacency, sphere.index,
                                              selection, 1, Falloff::alps, {});
  for (const glm::dvec3 a : {glm::dvec3(0.3, 0.1, 0.0), glm::dvec3(-1.0, 2.0, 0.5)})
    set_deformation_offset(a, deformation, sphere.mesh);
  EXPECT_NE(snapshot(sphere.mesh), rest);
  set_deformation_offset(glm::dvec3(0.0), deformation, sphere.mesh);
  EXPECT_EQ(snapshot(sphere.mesh), rest);
}

TEST(Deformation, ASelectionOfOnlyTheApexMovesTheApexByA) {
  MeshArrays arrays;
  plane_grid(2, arrays);
  testing::TestMesh grid = make_test_mesh(arrays);
  const testing::MeshSnapshot rest = snapshot(grid.mesh);
  Deformation deformation =
      begin_deformation(grid.mesh, grid.adjacency, grid.index, {}, 4, Falloff::bell, {});
  set_deformation_offset({0.25, 0.5, -1.0}, deformation, grid.mesh);
  EXPECT_EQ(grid.mesh.point(grid.mesh.vertex_handle(4)), Point(0.25f, 0.5f, -1.0f));
  EXPECT_EQ(deformation.moved, std::vector<uint32_t>{4});
  const testing::MeshSnapshot now = snapshot(grid.mesh);
  for (size_t k = 0; k < rest.points.size(); ++k)
    if (k / 3 != 4) {
      EXPECT_EQ(now.points[k], rest.points[k]);
    }
}

// The normals written while deforming match normals computed from scratch on the deformed shape.
void expect_normals_match_recomputed(const testing::TestMesh& deformed) {
  Mesh copy = deformed.mesh;
  update_normals(deformed.adjacency, copy);
  for (const auto v : copy.vertices()) {
    const Normal a = deformed.mesh.normal(v);
    const Normal b = copy.normal(v);
    EXPECT_NEAR((a - b).norm(), 0.0f, 2e-5f) << "vertex " << v.idx();
  }
}

TEST(Deformation, VertexNormalsFollowTheOffset) {
  MeshArrays arrays;
  icosphere(6, arrays);
  testing::TestMesh sphere = make_test_mesh(arrays);
  std::vector<uint32_t> selection;
  for (uint32_t v = 0; v < arrays.points.size(); ++v)
    if (arrays.points[v][2] > 0.0f) selection.push_back(v);
  Deformation deformation = begin_deformation(sphere.mesh, sphere.adjacency, sphere.index,
                                              selection, selection[3], Falloff::cusp, {});
  set_deformation_offset({0.2, -0.4, 0.6}, deformation, sphere.mesh);
  expect_normals_match_recomputed(sphere);
  set_deformation_offset({-0.7, 0.1, 0.05}, deformation, sphere.mesh);
  expect_normals_match_recomputed(sphere);
}

TEST(Deformation, MirrorMovesTheOtherSideAsTheMirrorImage) {
  MeshArrays arrays;
  uv_sphere(12, 24, arrays);
  testing::TestMesh sphere = make_test_mesh(arrays);
  const MirrorPlane plane{{1.0, 0.0, 0.0}, 0.0};
  // Around a vertex at x > 0, reaching across the plane.
  const uint32_t apex = 1 + 4 * 24 + 2;
  const glm::dvec3 p_a = position(sphere.mesh, apex);
  std::vector<uint32_t> selection;
  for (uint32_t v = 0; v < arrays.points.size(); ++v)
    if (glm::length(position(sphere.mesh, v) - p_a) < 1.2) selection.push_back(v);
  const std::vector<glm::dvec3> rest = [&] {
    std::vector<glm::dvec3> points;
    for (uint32_t v = 0; v < arrays.points.size(); ++v)
      points.push_back(position(sphere.mesh, v));
    return points;
  }();
  Deformation deformation = begin_deformation(sphere.mesh, sphere.adjacency, sphere.index,
                                              selection, apex, Falloff::smooth, plane);
  EXPECT_EQ(deformation.unmatched_mirror_vertices, 0u);
  set_deformation_offset({0.15, 0.2, -0.1}, deformation, sphere.mesh);
  EXPECT_NEAR(glm::length(position(sphere.mesh, apex) - (p_a + glm::dvec3(0.15, 0.2, -0.1))), 0.0,
              1e-6);
  size_t checked = 0;
  for (uint32_t v = 0; v < arrays.points.size(); ++v) {
    if (std::fabs(rest[v].x) < 1e-6) {
      EXPECT_NEAR(position(sphere.mesh, v).x, rest[v].x, 1e-6)
          << "vertex " << v << " left the plane";
      continue;
    }
    // The vertex at the mirror image of v at rest is now at the mirror image of v.
    for (uint32_t w = 0; w < arrays.points.size(); ++w)
      if (glm::length(plane.reflect_point(rest[v]) - rest[w]) < 1e-5) {
        EXPECT_NEAR(
            glm::length(plane.reflect_point(position(sphere.mesh, v)) - position(sphere.mesh, w)),
            0.0, 1e-5)
            << v << " and " << w;
        ++checked;
      }
  }
  EXPECT_GT(checked, 100u);
  expect_normals_match_recomputed(sphere);
}

TEST(DeformationSession, TheApexJoinsTheSelectionAndUndoRestoresEverything) {
  Session session;
  apply_lines(session, {R"({"ev":"cmd","name":"primitive","shape":"icosphere","level":3})",
                        R"({"ev":"cmd","name":"select","vertices":[12,13,14,15]})"});
  const testing::MeshSnapshot before = snapshot(session.mesh());
  const Selection selection_before = session.selection();
  apply_lines(session, {R"({"ev":"cmd","name":"deform","apex":0,"offset":[0.1,0.1,0.1]})",
                        R"({"ev":"cmd","name":"deform","apex":0,"offset":[0.0,0.5,0.0]})"});
  EXPECT_EQ(session.selection().vertices[0], 1);
  // The offset is absolute: the second command replaces the first.
  EXPECT_EQ(session.mesh().point(session.mesh().vertex_handle(0)),
            Point(-0.5257311f, 0.8506508f + 0.5f, 0.0f));
  apply_lines(session, {R"({"ev":"cmd","name":"commit"})"});
  const testing::MeshSnapshot after = snapshot(session.mesh());
  // Committed normals are exactly the ones computed from scratch.
  Mesh recomputed = session.mesh();
  update_normals(session.adjacency(), recomputed);
  EXPECT_EQ(snapshot(recomputed), after);

  apply_lines(session, {R"({"ev":"cmd","name":"undo"})"});
  EXPECT_EQ(snapshot(session.mesh()), before);
  EXPECT_EQ(session.selection().vertices, selection_before.vertices);
  apply_lines(session, {R"({"ev":"cmd","name":"redo"})"});
  EXPECT_EQ(snapshot(session.mesh()), after);
  EXPECT_EQ(session.selection().vertices[0], 1);
}

TEST(DeformationSession, ChangingTheFalloffReweightsTheRunningDeformation) {
  Session session;
  apply_lines(session, {R"({"ev":"cmd","name":"primitive","shape":"grid","segments":4})",
                        R"({"ev":"cmd","name":"select","vertices":[6,7,8,11,12,13,16,17,18]})",
                        R"({"ev":"cmd","name":"falloff","falloff":"box"})",
                        R"({"ev":"cmd","name":"deform","apex":12,"offset":[0,0,0.5]})"});
  EXPECT_EQ(session.mesh().point(session.mesh().vertex_handle(6))[2], 0.5f);
  apply_lines(session, {R"({"ev":"cmd","name":"falloff","falloff":"linear"})"});
  EXPECT_EQ(session.mesh().point(session.mesh().vertex_handle(6))[2], 0.0f);
  EXPECT_EQ(session.mesh().point(session.mesh().vertex_handle(12))[2], 0.5f);
  apply_lines(session, {R"({"ev":"cmd","name":"cancel"})"});
  EXPECT_EQ(session.mesh().point(session.mesh().vertex_handle(12))[2], 0.0f);
  EXPECT_EQ(session.history().undo_count(), 1u);  // only the select
}

TEST(DeformationSession, UndoWhileDeformingCancelsTheDeformation) {
  Session session;
  apply_lines(session, {R"({"ev":"cmd","name":"primitive","shape":"grid","segments":2})"});
  const testing::MeshSnapshot before = snapshot(session.mesh());
  apply_lines(session, {R"({"ev":"cmd","name":"deform","apex":4,"offset":[0,0,1]})"});
  const ApplyResult undo = apply_line(session, R"({"ev":"cmd","name":"undo"})");
  EXPECT_EQ(undo.notices, std::vector<std::string>{"cancelled the deformation"});
  EXPECT_EQ(snapshot(session.mesh()), before);
  EXPECT_EQ(session.deformation(), nullptr);
  EXPECT_EQ(session.selection().vertices[4], 0);
}

}  // namespace
}  // namespace ballmouse::sculpt
