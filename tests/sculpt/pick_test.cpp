// Picking through the model-space tree against brute force over every triangle.
#include "host/sculpt/pick.h"

#include <gtest/gtest.h>

#include <glm/gtc/matrix_transform.hpp>
#include <random>

#include "host/sculpt/icosphere.h"
#include "host/sculpt/ray_cast.h"
#include "tests/sculpt/sculpt_test_support.h"

namespace ballmouse::sculpt {
namespace {

using testing::make_test_mesh;

glm::dvec3 as_dvec3(const Point& p) {
  return {p[0], p[1], p[2]};
}

struct BruteHit {
  std::optional<uint32_t> face;
  double s = 0.0;
};

BruteHit brute_force_pick(const testing::TestMesh& built, const Ray& ray) {
  BruteHit best;
  const Point* points = built.mesh.points();
  for (uint32_t t = 0; t < built.index.triangles.size(); ++t) {
    const IndexedTriangle& triangle = built.index.triangles[t];
    const auto s = intersect_triangle(ray, as_dvec3(points[triangle.a]),
                                      as_dvec3(points[triangle.b]), as_dvec3(points[triangle.c]));
    if (s && *s >= 0.0 && *s <= 1.0 && (!best.face || *s < best.s)) {
      best.face = triangle.face;
      best.s = *s;
    }
  }
  return best;
}

TransformChain random_chain(std::mt19937& random, ProjectionKind kind) {
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  TransformChain chain = default_transform_chain(Viewport{800, 600});
  chain.projection.kind = kind;
  chain.node = glm::rotate(
      glm::translate(glm::dmat4(1.0), {0.3 * unit(random), 0.3 * unit(random), unit(random)}),
      3.0 * unit(random), glm::dvec3(unit(random), unit(random), unit(random) + 2.0));
  return chain;
}

TEST(Pick, AgreesWithBruteForceOverEveryTriangle) {
  MeshArrays arrays;
  icosphere(8, arrays);
  const testing::TestMesh sphere = make_test_mesh(arrays);
  std::mt19937 random(11);
  std::uniform_real_distribution<double> x(100.0, 700.0);
  std::uniform_real_distribution<double> y(50.0, 550.0);
  size_t hits = 0;
  size_t misses = 0;
  for (const auto kind : {ProjectionKind::perspective, ProjectionKind::orthographic})
    for (int view = 0; view < 6; ++view) {
      const TransformChain chain = random_chain(random, kind);
      for (int i = 0; i < 80; ++i) {
        const glm::dvec2 cursor(x(random), y(random));
        const BruteHit expected = brute_force_pick(sphere, cursor_ray(chain, cursor));
        const Pick picked = pick(sphere.mesh, sphere.adjacency, sphere.index, chain, cursor, 8.0);
        ASSERT_EQ(picked.face, expected.face) << "cursor " << cursor.x << ", " << cursor.y;
        if (!expected.face) {
          ++misses;
          continue;
        }
        ++hits;
        EXPECT_EQ(picked.s, expected.s);
        // The corner of the hit face nearest the cursor on screen.
        double nearest = 1e300;
        uint32_t corner = 0;
        for (uint32_t k = sphere.adjacency.face_offsets[*expected.face];
             k < sphere.adjacency.face_offsets[*expected.face + 1]; ++k) {
          const uint32_t v = sphere.adjacency.face_vertices[k];
          const double d = glm::length(project_to_window(chain.model_to_clip(), chain.viewport,
                                                         as_dvec3(sphere.mesh.points()[v]))
                                           .position -
                                       cursor);
          if (d < nearest) {
            nearest = d;
            corner = v;
          }
        }
        EXPECT_EQ(picked.vertex, corner);
        ASSERT_TRUE(picked.edge);
        const auto edge = sphere.mesh.edge_handle(static_cast<int>(*picked.edge));
        EXPECT_TRUE(sphere.mesh.face_handle(sphere.mesh.halfedge_handle(edge, 0)).idx() ==
                        static_cast<int>(*expected.face) ||
                    sphere.mesh.face_handle(sphere.mesh.halfedge_handle(edge, 1)).idx() ==
                        static_cast<int>(*expected.face));
      }
    }
  EXPECT_GT(hits, 300u);
  EXPECT_GT(misses, 50u);
}

TEST(Pick, TheFrontOfASphereFromTheDefaultView) {
  MeshArrays arrays;
  icosphere(16, arrays);
  const testing::TestMesh sphere = make_test_mesh(arrays);
  const TransformChain chain = default_transform_chain(Viewport{1280, 720});
  const Pick picked = pick(sphere.mesh, sphere.adjacency, sphere.index, chain, {640, 360}, 8.0);
  ASSERT_TRUE(picked.face);
  EXPECT_NEAR(picked.point.x, 0.0, 1e-9);
  EXPECT_NEAR(picked.point.y, 0.0, 1e-9);
  EXPECT_NEAR(picked.point.z, 1.0, 0.005);  // the front, not the back at z = -1
  EXPECT_NEAR(sphere.mesh.point(sphere.mesh.vertex_handle(static_cast<int>(*picked.vertex))).norm(),
              1.0, 1e-6);
}

TEST(Pick, FindsAVertexWithoutFacesNearTheCursor) {
  MeshArrays arrays;
  icosphere(2, arrays);
  arrays.points.emplace_back(1.5f, 0.5f, 0.0f);  // beside the sphere, no face
  const testing::TestMesh built = make_test_mesh(arrays);
  const TransformChain chain = default_transform_chain(Viewport{1280, 720});
  const glm::dvec2 lone =
      project_to_window(chain.model_to_clip(), chain.viewport, {1.5, 0.5, 0.0}).position;
  const Pick near =
      pick(built.mesh, built.adjacency, built.index, chain, lone + glm::dvec2(3, 4), 8.0);
  EXPECT_FALSE(near.face);
  EXPECT_EQ(near.vertex, static_cast<uint32_t>(arrays.points.size() - 1));
  EXPECT_FALSE(near.edge);
  const Pick far =
      pick(built.mesh, built.adjacency, built.index, chain, lone + glm::dvec2(9, 0), 8.0);
  EXPECT_FALSE(far.vertex);
}

}  // namespace
}  // namespace ballmouse::sculpt
