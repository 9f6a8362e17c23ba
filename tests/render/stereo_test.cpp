// Stereo: the eye matrices (zero parallax at the centre of rotation, crossed in front of it),
// the anaglyph's channels and the side-by-side halves.
#include <gtest/gtest.h>

#include "host/app/render/scene_renderer.h"
#include "host/app/render/view_matrices.h"
#include "tests/render/render_test_support.h"

namespace ballmouse::app {
namespace {

using testing::apply_line;
using testing::bounds_of;
using testing::kHeight;
using testing::kWidth;
using testing::RenderTest;
using testing::Rgb;
using testing::start_session;
using testing::test_settings;

constexpr const char* kSphere = R"({"ev":"cmd","name":"primitive","shape":"uvsphere"})";

glm::dvec2 ndc(const ViewMatrices& view, const glm::dvec3& p) {
  const glm::dvec4 clip = view.model_to_clip() * glm::dvec4(p, 1.0);
  return glm::dvec2(clip) / clip.w;
}

TEST(EyeView, ThePlaneThroughTheCentreOfRotationHasNoParallax) {
  const sculpt::TransformChain chain = sculpt::default_transform_chain({kWidth, kHeight});
  const ViewMatrices left = eye_view(chain, Eye::left, 0.2, chain.viewport);
  const ViewMatrices right = eye_view(chain, Eye::right, 0.2, chain.viewport);
  // The centre of rotation and any point beside it at its depth: the same in both eyes.
  for (const glm::dvec3 p : {glm::dvec3(0.0), glm::dvec3(0.7, -0.4, 0.0)}) {
    EXPECT_NEAR(ndc(left, p).x, ndc(right, p).x, 1e-12);
    EXPECT_NEAR(ndc(left, p).y, ndc(right, p).y, 1e-12);
  }
  // Nearer: crossed (the left eye sees it further right); farther: uncrossed. Never vertical.
  const glm::dvec3 near_point(0.0, 0.3, 1.0);
  const glm::dvec3 far_point(0.0, 0.3, -1.0);
  EXPECT_GT(ndc(left, near_point).x, ndc(right, near_point).x + 0.01);
  EXPECT_LT(ndc(left, far_point).x, ndc(right, far_point).x - 0.01);
  EXPECT_NEAR(ndc(left, near_point).y, ndc(right, near_point).y, 1e-12);
  // Without separation, both eyes are the centre view.
  const ViewMatrices centre = centre_view(chain);
  const ViewMatrices none = eye_view(chain, Eye::left, 0.0, chain.viewport);
  EXPECT_NEAR(ndc(none, near_point).x, ndc(centre, near_point).x, 1e-12);
}

TEST(EyeView, ConvergesAtTheCentreOfRotationWhereverItIs) {
  sculpt::TransformChain chain = sculpt::default_transform_chain({kWidth, kHeight});
  chain.node[3] = glm::dvec4(0.3, 0.1, -1.5, 1.0);  // the centre moved away from the eye
  EXPECT_NEAR(convergence_distance(chain), 5.0, 1e-12);
  chain.node[3] = glm::dvec4(0.0, 0.0, 4.0, 1.0);  // behind the eye: the default distance
  EXPECT_NEAR(convergence_distance(chain), 3.5, 1e-12);
}

TEST_F(RenderTest, AnaglyphPutsTheLeftEyeInRedAndTheRightInGreenAndBlue) {
  sculpt::Session session;
  start_session(session, kSphere);
  // Moved toward the eye, in front of the centre of rotation's plane, so that the separation
  // shows as crossed parallax.
  apply_line(session, R"({"ev":"cmd","name":"pivot","point":[0,0,-1.5]})");
  RenderSettings settings = test_settings();
  settings.stereo = StereoMode::anaglyph;
  settings.eye_separation = 0.3;
  const Image image = render(session, settings);

  const testing::Bounds red = bounds_of(image, [](const Rgb& p) { return p.r > 4; });
  const testing::Bounds cyan = bounds_of(image, [](const Rgb& p) { return p.g > 4 || p.b > 4; });
  ASSERT_FALSE(red.empty());
  ASSERT_FALSE(cyan.empty());
  // Crossed parallax: the left eye's (red) image lies to the right of the right eye's.
  EXPECT_GT(red.centre_x(), cyan.centre_x() + 3.0);
  EXPECT_NEAR(red.max_x - red.min_x, cyan.max_x - cyan.min_x, 2);
  EXPECT_EQ(red.min_y, cyan.min_y);
  EXPECT_EQ(red.max_y, cyan.max_y);
  // At the left fringe only the right eye's image, at the right fringe only the left eye's.
  for (int y = 0; y < kHeight; ++y) {
    for (int x = 0; x < kWidth; ++x) {
      const Rgb p = testing::pixel(image, x, y);
      if (x < red.min_x) {
        ASSERT_EQ(p.r, 0) << x << "," << y;
      }
      if (x > cyan.max_x) {
        ASSERT_TRUE(p.g == 0 && p.b == 0) << x << "," << y;
      }
    }
  }
  // Where both see the object, each channel holds its own eye's shading of the same surface.
  const Rgb middle = testing::pixel(image, kWidth / 2, kHeight / 2);
  EXPECT_GT(middle.r, 40);
  EXPECT_GT(middle.g, 40);

  settings.stereo = StereoMode::off;
  const Image mono = render(session, settings);
  const testing::Bounds mono_red = bounds_of(mono, [](const Rgb& p) { return p.r > 4; });
  const testing::Bounds mono_cyan =
      bounds_of(mono, [](const Rgb& p) { return p.g > 4 || p.b > 4; });
  EXPECT_EQ(mono_red.min_x, mono_cyan.min_x);
  EXPECT_EQ(mono_red.max_x, mono_cyan.max_x);
}

TEST_F(RenderTest, SideBySideDrawsOneCopyInEachHalf) {
  sculpt::Session session;
  start_session(session, kSphere);
  // A wide view, so that the sphere fits in a half.
  apply_line(session, R"({"ev":"cmd","name":"projection","fov":80})");
  RenderSettings settings = test_settings();
  settings.stereo = StereoMode::side_by_side;
  const Image image = render(session, settings);
  const auto lit = [](const Rgb& p) { return testing::lit(p); };
  const testing::Bounds left = bounds_of(image, lit, 0, kWidth / 2);
  const testing::Bounds right = bounds_of(image, lit, kWidth / 2, kWidth);
  ASSERT_FALSE(left.empty());
  ASSERT_FALSE(right.empty());
  // Each copy inside its half, centred on it (the centre of rotation has no parallax), with
  // the half's own aspect ratio: as wide on screen as it is tall.
  EXPECT_GT(left.min_x, 0);
  EXPECT_LT(left.max_x, kWidth / 2 - 1);
  EXPECT_GT(right.min_x, kWidth / 2);
  EXPECT_NEAR(left.centre_x(), kWidth / 4.0 - 0.5, 1.5);
  EXPECT_NEAR(right.centre_x(), 3 * kWidth / 4.0 - 0.5, 1.5);
  EXPECT_NEAR(left.max_x - left.min_x, left.max_y - left.min_y, 2);
  EXPECT_EQ(left.min_y, right.min_y);
  EXPECT_EQ(left.max_y, right.max_y);
  // The same height as the mono view's copy.
  settings.stereo = StereoMode::off;
  const testing::Bounds mono = bounds_of(render(session, settings), lit);
  EXPECT_EQ(mono.min_y, left.min_y);
  EXPECT_EQ(mono.max_y, left.max_y);
}

}  // namespace
}  // namespace ballmouse::app
