// Vertex creation by two rays (docs/sculpting.md §2): the midpoint of the closest points, the
// angle and gap reported as quality, near-parallel rays refused; and the create tool in a session.
#include "host/sculpt/place_vertex_between_rays.h"

#include <gtest/gtest.h>

#include <cmath>

#include "tests/sculpt/sculpt_test_support.h"

namespace ballmouse::sculpt {
namespace {

using testing::apply_line;
using testing::apply_lines;

TEST(PlaceVertexBetweenRays, SkewLinesMeetHalfwayAcrossTheGap) {
  const Ray first{{0, 0, 0}, {1, 0, 0}};
  const Ray second{{0, 1, 1}, {0, 0, 1}};
  const RayPairPlacement placement = place_vertex_between_rays(first, second);
  ASSERT_TRUE(placement.placed);
  EXPECT_NEAR(glm::length(placement.point - glm::dvec3(0, 0.5, 0)), 0.0, 1e-15);
  EXPECT_NEAR(placement.gap, 1.0, 1e-15);
  EXPECT_NEAR(placement.angle, glm::radians(90.0), 1e-15);
  EXPECT_NEAR(placement.s, 0.0, 1e-15);
  EXPECT_NEAR(placement.t, -1.0, 1e-15);  // behind the second ray's eye
}

TEST(PlaceVertexBetweenRays, CrossingLinesGiveTheCrossing) {
  const Ray first{{-2, 1, 3}, {4, 0, 0}};
  const Ray second{{1, -1, 3}, {0, 1, 0}};
  const RayPairPlacement placement = place_vertex_between_rays(first, second);
  ASSERT_TRUE(placement.placed);
  EXPECT_NEAR(glm::length(placement.point - glm::dvec3(1, 1, 3)), 0.0, 1e-15);
  EXPECT_NEAR(placement.gap, 0.0, 1e-15);
  EXPECT_NEAR(placement.s, 0.75, 1e-15);
  EXPECT_NEAR(placement.t, 2.0, 1e-15);
}

TEST(PlaceVertexBetweenRays, ReportsTheAngleBetweenTheLines) {
  const double angle = glm::radians(30.0);
  const Ray first{{0, 0, 0}, {1, 0, 0}};
  const Ray second{{0, 0, 1}, {-std::cos(angle), -std::sin(angle), 0}};  // direction is ignored
  const RayPairPlacement placement = place_vertex_between_rays(first, second);
  ASSERT_TRUE(placement.placed);
  EXPECT_NEAR(placement.angle, angle, 1e-12);
  EXPECT_NEAR(glm::length(placement.point - glm::dvec3(0, 0, 0.5)), 0.0, 1e-12);
}

TEST(PlaceVertexBetweenRays, NearParallelRaysAreRefused) {
  const Ray first{{0, 0, 0}, {1, 0, 0}};
  const double just_under = kMinimumRayAngle * 0.99;
  EXPECT_FALSE(place_vertex_between_rays(
                   first, Ray{{0, 1, 0}, {std::cos(just_under), std::sin(just_under), 0}})
                   .placed);
  EXPECT_FALSE(place_vertex_between_rays(first, Ray{{0, 1, 0}, {2, 0, 0}}).placed);
  const double just_over = kMinimumRayAngle * 1.01;
  EXPECT_TRUE(place_vertex_between_rays(
                  first, Ray{{0, 1, 0}, {std::cos(just_over), std::sin(just_over), 0}})
                  .placed);
}

glm::dvec2 window_of(const Session& session, const glm::dvec3& p) {
  return project_to_window(session.chain().model_to_clip(), session.chain().viewport, p).position;
}

std::string mouse_at(const glm::dvec2& p) {
  char line[128];
  std::snprintf(line, sizeof line, "{\"ev\":\"mouse\",\"x\":%.17g,\"y\":%.17g}", p.x, p.y);
  return line;
}

TEST(CreateTool, TwoAimsFromViewsATurnApartPlaceTheVertex) {
  Session session;
  apply_lines(session, {R"({"ev":"cmd","name":"primitive","shape":"grid","segments":2})",
                        R"({"ev":"cmd","name":"tool","tool":"create"})"});
  const glm::dvec3 target(0.2, 0.3, 0.4);  // in front of the grid
  apply_lines(session, {mouse_at(window_of(session, target))});
  const ApplyResult first = apply_line(session, R"({"ev":"press","button":"left"})");
  ASSERT_EQ(first.kind, ApplyResult::Kind::done);
  ASSERT_TRUE(session.first_ray());
  EXPECT_EQ(first.notices, std::vector<std::string>{
                               "first ray set: turn the object and click on the same place again"});
  // Clicking again without turning: refused, and the first ray is kept.
  const ApplyResult again = apply_line(session, R"({"ev":"press","button":"left"})");
  EXPECT_EQ(again.kind, ApplyResult::Kind::refused);
  EXPECT_EQ(again.message,
            "the two rays are only 0.0 degrees apart: turn the object further before the second "
            "click");
  EXPECT_TRUE(session.first_ray());

  apply_lines(session, {R"({"ev":"release","button":"left"})",
                        R"({"ev":"motion","axes":[0,0,0,0,6434,0]})"});  // 90 degrees about Y
  apply_lines(session, {mouse_at(window_of(session, target))});
  const RayPairPlacement expected = place_vertex_between_rays(
      *session.first_ray(), cursor_ray(session.chain(), session.cursor()));
  const ApplyResult second = apply_line(session, R"({"ev":"press","button":"left"})");
  ASSERT_EQ(second.kind, ApplyResult::Kind::done) << second.message;
  ASSERT_EQ(session.mesh().n_vertices(), 10u);
  const Point& created = session.mesh().point(session.mesh().vertex_handle(9));
  EXPECT_NEAR(created[0], target.x, 1e-6);
  EXPECT_NEAR(created[1], target.y, 1e-6);
  EXPECT_NEAR(created[2], target.z, 1e-6);
  ASSERT_EQ(second.notices.size(), 1u);
  // Perspective: the two aims are not quite a quarter turn apart away from the centre.
  char angle[16];
  std::snprintf(angle, sizeof angle, "%.1f", glm::degrees(expected.angle));
  EXPECT_GT(expected.angle, glm::radians(85.0));
  EXPECT_EQ(
      second.notices[0].rfind(
          std::string("vertex 9 placed: the rays are ") + angle + " degrees apart and pass ", 0),
      0u)
      << second.notices[0];
  EXPECT_LT(expected.gap, 1e-9);
  EXPECT_FALSE(session.first_ray());
  EXPECT_TRUE(testing::mesh_is_valid(session.mesh()));

  apply_lines(session, {R"({"ev":"cmd","name":"undo"})"});
  EXPECT_EQ(session.mesh().n_vertices(), 9u);
}

}  // namespace
}  // namespace ballmouse::sculpt
