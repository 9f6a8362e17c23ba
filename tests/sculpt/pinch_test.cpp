// The pinch (docs/sculpting.md §1.6): after every mouse move the apex projects onto the cursor, at
// the depth it had, in perspective and orthographic views, whatever the ball did in between.
#include "host/sculpt/pinch.h"

#include <gtest/gtest.h>

#include <glm/gtc/matrix_transform.hpp>

#include "host/sculpt/apply_motion.h"
#include "tests/sculpt/sculpt_test_support.h"

namespace ballmouse::sculpt {
namespace {

using testing::apply_line;
using testing::apply_lines;

constexpr double kPixel = 0.01;  // the issue's tolerance

WindowPoint seen(const TransformChain& chain, const glm::dvec3& p) {
  return project_to_window(chain.model_to_clip(), chain.viewport, p);
}

class PinchMath : public ::testing::TestWithParam<ProjectionKind> {};

TEST_P(PinchMath, ApexStaysUnderTheCursorAtItsDepth) {
  TransformChain chain = default_transform_chain(Viewport{1024, 768});
  chain.projection.kind = GetParam();
  chain.model = glm::rotate(glm::dmat4(1.0), 0.7, glm::dvec3(0.2, 1.0, 0.1));
  glm::dvec3 apex(0.3, 0.6, 0.74);
  glm::dvec2 cursor = seen(chain, apex).position;
  const double depth = seen(chain, apex).depth;
  const glm::dvec2 moves[] = {{12.0, -7.5}, {-40.25, 3.0}, {0.5, 0.5}, {230.0, 180.0}};
  for (const glm::dvec2& move : moves) {
    apex = pinch_apex(chain, apex, move);
    cursor += move;
    const WindowPoint now = seen(chain, apex);
    EXPECT_NEAR(now.position.x, cursor.x, kPixel);
    EXPECT_NEAR(now.position.y, cursor.y, kPixel);
    EXPECT_NEAR(now.depth, depth, 1e-12);
  }
}

TEST_P(PinchMath, FarObjectsTakeLargerSteps) {
  auto step_length = [&](double distance) {
    TransformChain chain = default_transform_chain(Viewport{800, 600});
    chain.projection.kind = GetParam();
    chain.view = glm::translate(glm::dmat4(1.0), glm::dvec3(0.0, 0.0, -distance));
    const glm::dvec3 apex(0.0, 0.0, 1.0);
    return glm::length(pinch_apex(chain, apex, {10.0, 0.0}) - apex);
  };
  if (GetParam() == ProjectionKind::perspective)
    EXPECT_NEAR(step_length(10.0) / step_length(5.0), 9.0 / 4.0, 1e-9);  // eye distances 9 and 4
  else
    EXPECT_NEAR(step_length(10.0), step_length(5.0), 1e-12);
}

INSTANTIATE_TEST_SUITE_P(Projections, PinchMath,
                         ::testing::Values(ProjectionKind::perspective,
                                           ProjectionKind::orthographic));

class PinchSession : public ::testing::TestWithParam<std::string> {};

glm::dvec3 vertex_position(const Session& session, uint32_t v) {
  const Point& p = session.mesh().point(session.mesh().vertex_handle(static_cast<int>(v)));
  return {p[0], p[1], p[2]};
}

std::string mouse_at(const glm::dvec2& p) {
  return "{\"ev\":\"mouse\",\"x\":" + std::to_string(p.x) + ",\"y\":" + std::to_string(p.y) + "}";
}

TEST_P(PinchSession, CorrectionsFromAnotherViewAddIntoOneDeformation) {
  Session session;
  apply_lines(session, {"{\"ev\":\"viewport\",\"w\":1280,\"h\":720}",
                        "{\"ev\":\"cmd\",\"name\":\"projection\",\"kind\":\"" + GetParam() + "\"}",
                        R"({"ev":"cmd","name":"primitive","shape":"icosphere","level":3})",
                        R"({"ev":"cmd","name":"select-all"})",
                        R"({"ev":"cmd","name":"tool","tool":"deform"})"});
  const testing::MeshSnapshot rest = testing::snapshot(session.mesh());
  const size_t steps_before = session.history().undo_count();
  // The vertex nearest the middle of the front.
  uint32_t apex = 0;
  double best = 1e9;
  for (uint32_t v = 0; v < session.mesh().n_vertices(); ++v) {
    const WindowPoint w = seen(session.chain(), vertex_position(session, v));
    const double d = glm::length(w.position - glm::dvec2(600, 330));
    if (vertex_position(session, v).z > 0.5 && d < best) {
      best = d;
      apex = v;
    }
  }
  glm::dvec2 cursor = seen(session.chain(), vertex_position(session, apex)).position;
  const double depth = seen(session.chain(), vertex_position(session, apex)).depth;
  apply_lines(session, {mouse_at(cursor), R"({"ev":"press","button":"left"})"});
  ASSERT_NE(session.deformation(), nullptr);
  ASSERT_EQ(session.deformation()->apex, apex);
  for (const glm::dvec2 move : {glm::dvec2(5, -3), glm::dvec2(20, -10), glm::dvec2(-2.5, 40)}) {
    cursor += move;
    apply_lines(session, {mouse_at(cursor)});
    const WindowPoint now = seen(session.chain(), vertex_position(session, apex));
    EXPECT_NEAR(now.position.x, cursor.x, kPixel);
    EXPECT_NEAR(now.position.y, cursor.y, kPixel);
    EXPECT_NEAR(now.depth, depth, 1e-6);
  }
  apply_lines(session, {R"({"ev":"release","button":"left"})",
                        R"({"ev":"motion","axes":[0,0,0,0,2500,0]})"});  // about 35 degrees
  const glm::dvec3 offset_before = session.deformation()->offset;
  cursor = seen(session.chain(), vertex_position(session, apex)).position;
  const double turned_depth = seen(session.chain(), vertex_position(session, apex)).depth;
  apply_lines(session, {mouse_at(cursor), R"({"ev":"press","button":"left"})"});
  cursor += glm::dvec2(15, 8);
  apply_lines(session, {mouse_at(cursor), R"({"ev":"release","button":"left"})"});
  const WindowPoint now = seen(session.chain(), vertex_position(session, apex));
  EXPECT_NEAR(now.position.x, cursor.x, kPixel);
  EXPECT_NEAR(now.position.y, cursor.y, kPixel);
  EXPECT_NEAR(now.depth, turned_depth, 1e-6);
  EXPECT_GT(glm::length(session.deformation()->offset - offset_before), 0.0);

  // All of it is one step: one undo restores the rest shape bit for bit.
  apply_lines(session, {R"({"ev":"key","key":"enter"})"});
  EXPECT_EQ(session.history().undo_count(), steps_before + 1);
  apply_lines(session, {R"({"ev":"key","key":"z","mods":["ctrl"]})"});
  EXPECT_EQ(testing::snapshot(session.mesh()), rest);
}

TEST_P(PinchSession, PressingWhereThereIsNoVertexIsRefused) {
  Session session;
  apply_lines(session,
              {R"({"ev":"cmd","name":"primitive","shape":"icosphere","level":2})",
               R"({"ev":"cmd","name":"tool","tool":"deform"})", R"({"ev":"mouse","x":5,"y":5})"});
  const ApplyResult result = apply_line(session, R"({"ev":"press","button":"left"})");
  EXPECT_EQ(result.kind, ApplyResult::Kind::refused);
  EXPECT_EQ(result.message, "no vertex under the cursor to deform");
  EXPECT_EQ(session.deformation(), nullptr);
}

INSTANTIATE_TEST_SUITE_P(Projections, PinchSession,
                         ::testing::Values("perspective", "orthographic"));

}  // namespace
}  // namespace ballmouse::sculpt
