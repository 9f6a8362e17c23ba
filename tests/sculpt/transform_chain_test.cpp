// The transformation chain, scene in hand (docs/sculpting.md §1.2) and moving the centre of
// rotation (§1.7): the object turns about the centre, moves with the cap, and a moved centre
// leaves every vertex where it was on screen.
#include <gtest/gtest.h>

#include <cmath>
#include <glm/gtc/matrix_transform.hpp>
#include <random>

#include "host/sculpt/apply_motion.h"
#include "host/sculpt/cursor_ray.h"
#include "host/sculpt/move_pivot.h"
#include "host/sculpt/transform_chain.h"

namespace ballmouse::sculpt {
namespace {

TransformChain chain_of(ProjectionKind kind) {
  TransformChain chain = default_transform_chain(Viewport{1280, 720});
  chain.projection.kind = kind;
  return chain;
}

glm::dvec2 window_of(const TransformChain& chain, const glm::dvec3& p) {
  return project_to_window(chain.model_to_clip(), chain.viewport, p).position;
}

glm::dvec3 eye_of(const TransformChain& chain, const glm::dvec3& p) {
  return glm::dvec3(chain.model_to_eye() * glm::dvec4(p, 1.0));
}

// A chain turned and moved off its defaults, with the centre away from the object's origin.
TransformChain awkward_chain(ProjectionKind kind) {
  TransformChain chain = chain_of(kind);
  chain.model =
      glm::rotate(glm::translate(glm::dmat4(1.0), {0.3, -0.2, 0.1}), 0.4, {1.0, 2.0, 0.5});
  chain.node =
      glm::rotate(glm::translate(glm::dmat4(1.0), {-0.1, 0.2, -0.5}), 1.1, {0.0, 1.0, 0.3});
  return chain;
}

TEST(TransformChain, TheOriginIsInTheMiddleOfTheViewport) {
  for (const auto kind : {ProjectionKind::perspective, ProjectionKind::orthographic}) {
    const TransformChain chain = chain_of(kind);
    const WindowPoint centre = project_to_window(chain.model_to_clip(), chain.viewport, {0, 0, 0});
    EXPECT_NEAR(centre.position.x, 640.0, 1e-9);
    EXPECT_NEAR(centre.position.y, 360.0, 1e-9);
    EXPECT_GT(centre.depth, -1.0);
    EXPECT_LT(centre.depth, 1.0);
    // Window y grows downwards: a point above the origin is higher up on screen.
    EXPECT_LT(window_of(chain, {0, 0.5, 0}).y, 360.0);
    EXPECT_GT(window_of(chain, {0.5, 0, 0}).x, 640.0);
  }
}

TEST(TransformChain, CursorRayPassesThroughTheCursor) {
  for (const auto kind : {ProjectionKind::perspective, ProjectionKind::orthographic}) {
    const TransformChain chain = awkward_chain(kind);
    const glm::dvec2 cursor(211.5, 603.25);
    const Ray ray = cursor_ray(chain, cursor);
    for (const double s : {0.0, 0.03, 0.5, 1.0}) {
      const glm::dvec2 seen = window_of(chain, ray.at(s));
      EXPECT_NEAR(seen.x, cursor.x, 1e-6);
      EXPECT_NEAR(seen.y, cursor.y, 1e-6);
    }
    EXPECT_NEAR(project_to_window(chain.model_to_clip(), chain.viewport, ray.at(0.0)).depth, -1.0,
                1e-9);
    EXPECT_NEAR(project_to_window(chain.model_to_clip(), chain.viewport, ray.at(1.0)).depth, 1.0,
                1e-9);
  }
}

TEST(SceneInHand, RotationTurnsTheObjectRightHandedAboutTheCentre) {
  TransformChain chain = chain_of(ProjectionKind::perspective);
  MotionSettings settings;
  settings.rotation_gain = 0.001;
  const glm::dvec3 centre_before = eye_of(chain, {0, 0, 0});
  apply_motion({0, 0, 0, 0, 300, 0}, settings, chain);  // about the eye's Y axis, 0.3 rad
  EXPECT_NEAR(glm::length(eye_of(chain, {0, 0, 0}) - centre_before), 0.0, 1e-12);
  // Right-handed about +Y: +X turns toward -Z.
  const glm::dvec3 offset = eye_of(chain, {1, 0, 0}) - centre_before;
  EXPECT_NEAR(offset.x, std::cos(0.3), 1e-12);
  EXPECT_NEAR(offset.y, 0.0, 1e-12);
  EXPECT_NEAR(offset.z, -std::sin(0.3), 1e-12);
}

TEST(SceneInHand, RotationIsAboutTheCurrentCentre) {
  TransformChain chain = awkward_chain(ProjectionKind::perspective);
  const glm::dvec3 centre_world = glm::dvec3(chain.node[3]);
  const glm::dvec3 centre_eye = glm::dvec3(chain.view * glm::dvec4(centre_world, 1.0));
  apply_motion({0, 0, 0, 120, -340, 55}, MotionSettings{}, chain);
  EXPECT_NEAR(glm::length(glm::dvec3(chain.view * chain.node[3]) - centre_eye), 0.0, 1e-12);
}

TEST(SceneInHand, TranslationFollowsTheCapAndScalesWithDistance) {
  MotionSettings settings;
  settings.translation_gain = 0.001;
  for (const double distance : {2.0, 8.0}) {
    TransformChain chain = chain_of(ProjectionKind::perspective);
    chain.view = glm::translate(glm::dmat4(1.0), {0.0, 0.0, -distance});
    const glm::dvec3 before = eye_of(chain, {0, 0, 0});
    const glm::dvec2 window_before = window_of(chain, {0, 0, 0});
    apply_motion({100, -50, 20, 0, 0, 0}, settings, chain);
    const glm::dvec3 moved = eye_of(chain, {0, 0, 0}) - before;
    EXPECT_NEAR(moved.x, 0.1 * distance, 1e-12);
    EXPECT_NEAR(moved.y, -0.05 * distance, 1e-12);
    EXPECT_NEAR(moved.z, 0.02 * distance, 1e-12);  // +Z: toward the user
    // Without the push toward the user the shift on screen would be the same at any distance.
    TransformChain flat = chain_of(ProjectionKind::perspective);
    flat.view = glm::translate(glm::dmat4(1.0), {0.0, 0.0, -distance});
    apply_motion({100, 0, 0, 0, 0, 0}, settings, flat);
    EXPECT_NEAR(window_of(flat, {0, 0, 0}).x - window_before.x,
                0.1 / std::tan(glm::radians(20.0)) * 360.0, 1e-6);
  }
}

TEST(SceneInHand, LocksAndDominantAxis) {
  MotionSettings settings;
  settings.translation_gain = 0.001;
  settings.rotation_gain = 0.001;
  settings.translation_locked = true;
  TransformChain chain = chain_of(ProjectionKind::perspective);
  apply_motion({500, 500, 500, 0, 100, 0}, settings, chain);
  EXPECT_NEAR(glm::length(eye_of(chain, {0, 0, 0}) - glm::dvec3(0, 0, -3.5)), 0.0, 1e-12);
  EXPECT_NEAR(eye_of(chain, {1, 0, 0}).z, -3.5 - std::sin(0.1), 1e-12);

  settings.translation_locked = false;
  settings.rotation_locked = true;
  chain = chain_of(ProjectionKind::perspective);
  apply_motion({100, 0, 0, 900, 900, 900}, settings, chain);
  EXPECT_NEAR(eye_of(chain, {1, 0, 0}).x - eye_of(chain, {0, 0, 0}).x, 1.0, 1e-12);
  EXPECT_NEAR(eye_of(chain, {0, 0, 0}).x, 0.35, 1e-12);

  settings.rotation_locked = false;
  settings.dominant_axis = true;
  chain = chain_of(ProjectionKind::perspective);
  apply_motion({100, -300, 20, 250, 0, 10}, settings, chain);  // -300 on ty wins
  EXPECT_NEAR(glm::length(eye_of(chain, {0, 0, 0}) - glm::dvec3(0, -1.05, -3.5)), 0.0, 1e-12);
  EXPECT_NEAR(eye_of(chain, {1, 0, 0}).x - eye_of(chain, {0, 0, 0}).x, 1.0, 1e-12);
}

TEST(CentreOfRotation, MovingItLeavesEveryVertexWhereItWasOnScreen) {
  std::mt19937 random(7);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  for (const auto kind : {ProjectionKind::perspective, ProjectionKind::orthographic}) {
    TransformChain chain = awkward_chain(kind);
    std::vector<glm::dvec3> points;
    for (int i = 0; i < 200; ++i)
      points.emplace_back(unit(random), unit(random), unit(random));
    std::vector<glm::dvec2> before;
    for (const auto& p : points)
      before.push_back(window_of(chain, p));
    const glm::dvec2 centre_before = project_to_window(chain.projection_matrix() * chain.view,
                                                       chain.viewport, glm::dvec3(chain.node[3]))
                                         .position;
    const double depth_before = project_to_window(chain.projection_matrix() * chain.view,
                                                  chain.viewport, glm::dvec3(chain.node[3]))
                                    .depth;
    move_pivot({35.0, -12.5}, chain);
    for (size_t i = 0; i < points.size(); ++i) {
      const glm::dvec2 after = window_of(chain, points[i]);
      EXPECT_NEAR(after.x, before[i].x, 1e-7);
      EXPECT_NEAR(after.y, before[i].y, 1e-7);
    }
    // The centre itself followed the mouse at its own depth.
    const WindowPoint centre = project_to_window(chain.projection_matrix() * chain.view,
                                                 chain.viewport, glm::dvec3(chain.node[3]));
    EXPECT_NEAR(centre.position.x, centre_before.x + 35.0, 1e-7);
    EXPECT_NEAR(centre.position.y, centre_before.y - 12.5, 1e-7);
    EXPECT_NEAR(centre.depth, depth_before, 1e-12);

    // Centre on a picked point: the same guarantee.
    set_pivot({0.4, 0.4, -0.2}, chain);
    for (size_t i = 0; i < points.size(); ++i)
      EXPECT_NEAR(glm::length(window_of(chain, points[i]) - before[i]), 0.0, 1e-7);
    EXPECT_EQ(glm::dvec3(chain.node[3]), glm::dvec3(0.4, 0.4, -0.2));
  }
}

TEST(CentreOfRotation, TheBallThenTurnsTheObjectAboutTheNewCentre) {
  TransformChain chain = chain_of(ProjectionKind::perspective);
  set_pivot({0.0, 1.0, 0.0}, chain);  // the top of a unit sphere
  const glm::dvec2 top = window_of(chain, {0, 1, 0});
  apply_motion({0, 0, 0, 400, 300, -200}, MotionSettings{}, chain);
  EXPECT_NEAR(glm::length(window_of(chain, {0, 1, 0}) - top), 0.0, 1e-9);
  EXPECT_GT(glm::length(window_of(chain, {0, 0, 0}) - glm::dvec2(640, 360)), 1.0);
}

}  // namespace
}  // namespace ballmouse::sculpt
