// Sweep selection (paper 4.2): the disc test on known cases, the tree query against brute force
// while both cursor and object move, visibility, the modes, and selection editing.
#include "host/sculpt/swept_elements.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <glm/gtc/matrix_transform.hpp>
#include <random>

#include "host/sculpt/apply_motion.h"
#include "host/sculpt/icosphere.h"
#include "tests/sculpt/sculpt_test_support.h"

namespace ballmouse::sculpt {
namespace {

using testing::apply_line;
using testing::apply_lines;
using testing::make_test_mesh;

glm::dvec3 as_dvec3(const Point& p) {
  return {p[0], p[1], p[2]};
}

TransformChain orthographic_chain() {
  TransformChain chain = default_transform_chain(Viewport{1280, 720});
  chain.projection.kind = ProjectionKind::orthographic;
  chain.projection.half_height = 1.0;  // 360 pixels per unit
  return chain;
}

TEST(ElementSwept, TheCapsuleOfAMovingCursor) {
  const ViewFrame frame = view_frame(orthographic_chain());
  const glm::dvec3 origin(0.0);  // at (640, 360)
  EXPECT_TRUE(element_swept({&frame, {600, 360}}, {&frame, {680, 360}}, 1.0, &origin, 1));
  EXPECT_FALSE(element_swept({&frame, {600, 370}}, {&frame, {680, 370}}, 9.99, &origin, 1));
  EXPECT_TRUE(element_swept({&frame, {600, 370}}, {&frame, {680, 370}}, 10.0, &origin, 1));
  // Beyond the end of the path only the end disc counts.
  EXPECT_FALSE(element_swept({&frame, {500, 360}}, {&frame, {620, 360}}, 19.0, &origin, 1));
  // An edge crossing the path between its ends is swept, though both ends stay far away.
  const glm::dvec3 edge[2] = {{-0.5, 0.3, 0.0}, {0.5, -0.3, 0.0}};
  EXPECT_TRUE(element_swept({&frame, {640, 300}}, {&frame, {640, 420}}, 1.0, edge, 2));
  EXPECT_FALSE(element_swept({&frame, {900, 300}}, {&frame, {900, 420}}, 1.0, edge, 2));
}

TEST(ElementSwept, WhatTheBallTurnsUnderAStillCursor) {
  TransformChain chain = orthographic_chain();
  const ViewFrame before = view_frame(chain);
  MotionSettings settings;
  settings.rotation_gain = glm::pi<double>() / 1000.0;
  apply_motion({0, 0, 0, 0, 1000, 0}, settings, chain);  // half a turn about Y
  const ViewFrame after = view_frame(chain);
  const glm::dvec3 p(0.5, 0.0, 0.0);  // from x = 820 to x = 460: through the cursor
  EXPECT_TRUE(element_swept({&before, {640, 360}}, {&after, {640, 360}}, 2.0, &p, 1));
  EXPECT_FALSE(element_swept({&before, {640, 400}}, {&after, {640, 400}}, 2.0, &p, 1));
}

std::vector<uint32_t> brute_force(const testing::TestMesh& built, const SweepMoment& before,
                                  const SweepMoment& after, double radius, Element kind) {
  const Mesh& mesh = built.mesh;
  std::vector<uint32_t> swept;
  if (kind == Element::vertex) {
    for (uint32_t v = 0; v < mesh.n_vertices(); ++v) {
      const glm::dvec3 p = as_dvec3(mesh.points()[v]);
      if (element_swept(before, after, radius, &p, 1)) swept.push_back(v);
    }
  } else if (kind == Element::edge) {
    for (const auto edge : mesh.edges()) {
      const glm::dvec3 ends[2] = {as_dvec3(mesh.point(edge.v0())), as_dvec3(mesh.point(edge.v1()))};
      if (element_swept(before, after, radius, ends, 2))
        swept.push_back(static_cast<uint32_t>(edge.idx()));
    }
  } else {
    for (uint32_t f = 0; f < mesh.n_faces(); ++f) {
      std::vector<glm::dvec3> corners;
      for (uint32_t k = built.adjacency.face_offsets[f]; k < built.adjacency.face_offsets[f + 1];
           ++k)
        corners.push_back(as_dvec3(mesh.points()[built.adjacency.face_vertices[k]]));
      if (element_swept(before, after, radius, corners.data(), corners.size())) swept.push_back(f);
    }
  }
  return swept;
}

TEST(SweptElements, AgreeWithBruteForceWhileCursorAndObjectMove) {
  MeshArrays arrays;
  icosphere(6, arrays);
  const testing::TestMesh sphere = make_test_mesh(arrays);
  std::mt19937 random(5);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  size_t total = 0;
  for (const auto kind : {ProjectionKind::perspective, ProjectionKind::orthographic})
    for (const double distance : {3.5, 1.6, 0.6})  // at 0.6 the eye is inside the sphere
      for (int trial = 0; trial < 8; ++trial) {
        TransformChain chain = default_transform_chain(Viewport{900, 700});
        chain.projection.kind = kind;
        chain.view = glm::translate(glm::dmat4(1.0), {0.0, 0.0, -distance});
        apply_motion({0, 0, 0, static_cast<int16_t>(3000 * unit(random)),
                      static_cast<int16_t>(3000 * unit(random)), 0},
                     MotionSettings{}, chain);
        const ViewFrame before = view_frame(chain);
        apply_motion(
            {static_cast<int16_t>(200 * unit(random)), 0, 0,
             static_cast<int16_t>(400 * unit(random)), static_cast<int16_t>(400 * unit(random)),
             static_cast<int16_t>(400 * unit(random))},
            MotionSettings{}, chain);
        const ViewFrame after = view_frame(chain);
        const SweepMoment from{&before, {450 + 200 * unit(random), 350 + 200 * unit(random)}};
        const SweepMoment to{&after, {450 + 200 * unit(random), 350 + 200 * unit(random)}};
        const double radius = 3.0 + 20.0 * std::fabs(unit(random));
        for (const Element element : {Element::vertex, Element::edge, Element::face}) {
          std::vector<uint32_t> swept;
          swept_elements(sphere.mesh, sphere.adjacency, sphere.index, from, to, radius, element,
                         swept);
          EXPECT_EQ(swept, brute_force(sphere, from, to, radius, element))
              << element_name(element) << " trial " << trial << " distance " << distance;
          total += swept.size();
        }
      }
  EXPECT_GT(total, 1000u);
}

std::string mouse_at(double x, double y) {
  return "{\"ev\":\"mouse\",\"x\":" + std::to_string(x) + ",\"y\":" + std::to_string(y) + "}";
}

// Sweeps the cursor from (x0, y) to (x1, y) in ten steps with the left button held.
void sweep_across(Session& session, double x0, double x1, double y, const char* button = "left") {
  apply_lines(session,
              {mouse_at(x0, y), std::string("{\"ev\":\"press\",\"button\":\"") + button + "\"}"});
  for (int step = 1; step <= 10; ++step)
    apply_lines(session, {mouse_at(x0 + (x1 - x0) * step / 10, y)});
  apply_lines(session, {std::string("{\"ev\":\"release\",\"button\":\"") + button + "\"}"});
}

class SweepSession : public ::testing::Test {
 protected:
  void SetUp() override {
    apply_lines(session_, {R"({"ev":"viewport","w":1280,"h":720})",
                           R"({"ev":"cmd","name":"primitive","shape":"icosphere","level":3})",
                           R"({"ev":"cmd","name":"tool","tool":"select"})",
                           R"({"ev":"cmd","name":"sweep","radius":10})"});
  }
  std::vector<uint32_t> selected() const { return selected_indices(session_.selection().vertices); }

  Session session_;
};

TEST_F(SweepSession, SeeThroughTakesTheBackAndVisibleOnlyDoesNot) {
  const ViewFrame frame = view_frame(session_.chain());
  std::vector<uint32_t> expected_all;
  for (uint32_t v = 0; v < session_.mesh().n_vertices(); ++v) {
    const glm::dvec3 p = as_dvec3(session_.mesh().points()[v]);
    const WindowPoint w = project_to_window(frame.model_to_clip, frame.viewport, p);
    // Within 10 px of the path from (540, 360) to (740, 360).
    const double along = std::clamp(w.position.x, 540.0, 740.0);
    if (glm::length(w.position - glm::dvec2(along, 360.0)) <= 10.0) expected_all.push_back(v);
  }
  apply_lines(session_, {R"({"ev":"cmd","name":"sweep","visibility":"see-through"})"});
  sweep_across(session_, 540, 740, 360);
  EXPECT_EQ(selected(), expected_all);
  bool has_back = false;
  for (const uint32_t v : selected())
    has_back = has_back || session_.mesh().points()[v][2] < -0.5f;
  EXPECT_TRUE(has_back);

  apply_lines(session_, {R"({"ev":"cmd","name":"select-none"})",
                         R"({"ev":"cmd","name":"sweep","visibility":"visible-only"})"});
  sweep_across(session_, 540, 740, 360);
  std::vector<uint32_t> expected_visible;
  testing::TestMesh copy{session_.mesh(), session_.adjacency(), {}};
  build_spatial_index(copy.mesh, copy.adjacency, copy.index);
  for (const uint32_t v : expected_all)
    if (vertex_visible(copy.mesh, copy.adjacency, copy.index, frame, v))
      expected_visible.push_back(v);
  EXPECT_EQ(selected(), expected_visible);
  EXPECT_LT(expected_visible.size(), expected_all.size());
  for (const uint32_t v : selected())
    EXPECT_GT(session_.mesh().points()[v][2], 0.0f);
}

TEST_F(SweepSession, ToggleFlipsEachElementOncePerSweepAndOneUndoStepPerSweep) {
  apply_lines(session_, {R"({"ev":"cmd","name":"sweep","mode":"toggle"})"});
  sweep_across(session_, 600, 700, 360);
  const std::vector<uint32_t> first = selected();
  ASSERT_FALSE(first.empty());
  // Back and forth within one press: still toggled once.
  apply_lines(session_, {R"({"ev":"cmd","name":"select-none"})"});
  apply_lines(session_,
              {mouse_at(600, 360), R"({"ev":"press","button":"left"})", mouse_at(700, 360),
               mouse_at(600, 360), mouse_at(700, 360), R"({"ev":"release","button":"left"})"});
  EXPECT_EQ(selected(), first);
  // A second sweep toggles them back.
  sweep_across(session_, 600, 700, 360);
  EXPECT_TRUE(selected().empty());
  apply_lines(session_, {R"({"ev":"cmd","name":"undo"})"});
  EXPECT_EQ(selected(), first);
}

TEST_F(SweepSession, RightButtonRemovesAndTheBallSweepsUnderAStillCursor) {
  apply_lines(session_, {R"({"ev":"cmd","name":"select-all"})"});
  const size_t all = selected().size();
  sweep_across(session_, 600, 700, 360, "right");
  const size_t after_remove = selected().size();
  EXPECT_LT(after_remove, all);
  // Hold still and turn the object: what passes under the cursor is removed too.
  apply_lines(session_, {mouse_at(640, 300), R"({"ev":"press","button":"right"})",
                         R"({"ev":"motion","axes":[0,0,0,0,800,0]})",
                         R"({"ev":"motion","axes":[0,0,0,0,800,0]})",
                         R"({"ev":"release","button":"right"})"});
  EXPECT_LT(selected().size(), after_remove);
}

TEST_F(SweepSession, EdgeAndFaceSweepsSelectEdgesAndFaces) {
  apply_lines(session_, {R"({"ev":"cmd","name":"element","element":"face"})",
                         R"({"ev":"cmd","name":"sweep","visibility":"see-through"})"});
  sweep_across(session_, 640, 640, 360);
  // The faces under the disc at the front and those behind them.
  bool front = false;
  bool back = false;
  for (const uint32_t face : selected_indices(session_.selection().faces)) {
    const Normal n = session_.mesh().normal(session_.mesh().face_handle(static_cast<int>(face)));
    front = front || n[2] > 0.9f;
    back = back || n[2] < -0.9f;
  }
  EXPECT_TRUE(front);
  EXPECT_TRUE(back);
  apply_lines(session_, {R"({"ev":"cmd","name":"element","element":"edge"})",
                         R"({"ev":"cmd","name":"sweep","visibility":"visible-only"})"});
  sweep_across(session_, 600, 680, 360);
  EXPECT_FALSE(selected_indices(session_.selection().edges).empty());
  EXPECT_TRUE(selected().empty());
}

TEST(SelectionEditing, AllNoneInvertGrowAndShrinkByRings) {
  Session session;
  apply_lines(session, {R"({"ev":"cmd","name":"primitive","shape":"grid","segments":4})",
                        R"({"ev":"cmd","name":"select","vertices":[12]})",
                        R"({"ev":"cmd","name":"select-grow"})"});
  EXPECT_EQ(selected_indices(session.selection().vertices),
            (std::vector<uint32_t>{7, 11, 12, 13, 17}));
  apply_lines(session, {R"({"ev":"cmd","name":"select-grow","rings":1})"});
  EXPECT_EQ(selected_indices(session.selection().vertices).size(), 13u);
  apply_lines(session, {R"({"ev":"cmd","name":"select-shrink","rings":2})"});
  EXPECT_EQ(selected_indices(session.selection().vertices), std::vector<uint32_t>{12});
  apply_lines(session, {R"({"ev":"cmd","name":"select-invert"})"});
  EXPECT_EQ(selected_indices(session.selection().vertices).size(), 24u);
  apply_lines(session, {R"({"ev":"cmd","name":"select-all","element":"face"})"});
  EXPECT_EQ(selected_indices(session.selection().faces).size(), 16u);
  apply_lines(session, {R"({"ev":"cmd","name":"select-none","element":"vertex"})"});
  EXPECT_TRUE(selected_indices(session.selection().vertices).empty());
  apply_lines(session, {R"({"ev":"cmd","name":"select","faces":[5],"mode":"set"})",
                        R"({"ev":"cmd","name":"select-grow","element":"face"})"});
  EXPECT_EQ(selected_indices(session.selection().faces),
            (std::vector<uint32_t>{0, 1, 2, 4, 5, 6, 8, 9, 10}));
  apply_lines(session, {R"({"ev":"cmd","name":"select","edges":[[0,1],[6,7]]})"});
  EXPECT_EQ(selected_indices(session.selection().edges).size(), 2u);
  // Every one of these is an undo step.
  for (int i = 0; i < 9; ++i)
    apply_lines(session, {R"({"ev":"cmd","name":"undo"})"});
  EXPECT_EQ(selected_indices(session.selection().vertices), std::vector<uint32_t>{12});
}

}  // namespace
}  // namespace ballmouse::sculpt
