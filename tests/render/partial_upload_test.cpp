// While a deformation runs only its vertices travel to the GPU, and what is drawn from those
// partial uploads is exactly what a full upload of the same mesh draws.
#include <gtest/gtest.h>

#include "host/app/render/scene_renderer.h"
#include "tests/render/render_test_support.h"

namespace ballmouse::app {
namespace {

using testing::apply_line;
using testing::RenderTest;
using testing::start_session;
using testing::test_settings;

constexpr size_t kBytesPerVertex = 12 + 12 + 4;  // position, normal, deformation weight

// An icosphere of 10242 vertices and a selection of the cap around vertex 0, about 5% of it.
void start_deformable_sphere(sculpt::Session& session) {
  start_session(session, R"({"ev":"cmd","name":"primitive","shape":"icosphere","level":5})");
  const glm::dvec3 apex = testing::position(session, 0);
  std::string cap;
  for (uint32_t v = 0; v < session.mesh().n_vertices(); ++v)
    if (glm::dot(testing::position(session, v), apex) > 0.9)
      cap += (cap.empty() ? "" : ",") + std::to_string(v);
  apply_line(session, R"({"ev":"cmd","name":"select","vertices":[)" + cap + "]}");
}

void deform(sculpt::Session& session, double amount) {
  apply_line(session, R"({"ev":"cmd","name":"deform","apex":0,"offset":[)" +
                          std::to_string(amount) + ",0.1,0]}");
}

bool same_pixels(const Image& a, const Image& b) {
  return a.width == b.width && a.height == b.height && a.rgba == b.rgba;
}

TEST_F(RenderTest, ADeformationUploadsOnlyTheVerticesItMoves) {
  sculpt::Session session;
  start_deformable_sphere(session);
  const size_t vertices = session.mesh().n_vertices();
  const RenderSettings settings = test_settings();

  render(session, settings);
  EXPECT_TRUE(renderer_.last_stats().full_upload);
  EXPECT_EQ(renderer_.last_stats().uploaded_bytes, vertices * kBytesPerVertex);
  EXPECT_EQ(renderer_.last_stats().triangles, session.mesh().n_faces());
  render(session, settings);
  EXPECT_EQ(renderer_.last_stats().uploaded_bytes, 0u);

  for (int frame = 1; frame <= 4; ++frame) {
    deform(session, 0.1 * frame);
    const Image drawn = render(session, settings);
    const RenderStats stats = renderer_.last_stats();
    const sculpt::Deformation& deformation = *session.deformation();
    EXPECT_FALSE(stats.full_upload) << "frame " << frame;
    // Positions of the moved vertices and normals of the shaded ones (plus, on the first
    // frame, the weights), with small gaps merged: in proportion to them, far below the mesh.
    const size_t changed = 12 * (deformation.moved.size() + deformation.shaded.size());
    EXPECT_GE(stats.uploaded_bytes, changed) << "frame " << frame;
    EXPECT_LT(stats.uploaded_bytes, 3 * changed) << "frame " << frame;
    EXPECT_LT(stats.uploaded_bytes, vertices * kBytesPerVertex / 5) << "frame " << frame;

    SceneRenderer fresh;
    std::string error;
    ASSERT_TRUE(fresh.initialize(error)) << error;
    EXPECT_TRUE(same_pixels(drawn, render_with(fresh, session, settings))) << "frame " << frame;
  }

  // The commit recomputes the normals of the same region: still a partial upload.
  apply_line(session, R"({"ev":"cmd","name":"commit"})");
  const Image committed = render(session, settings);
  EXPECT_FALSE(renderer_.last_stats().full_upload);
  SceneRenderer fresh;
  std::string error;
  ASSERT_TRUE(fresh.initialize(error)) << error;
  EXPECT_TRUE(same_pixels(committed, render_with(fresh, session, settings)));

  // Undo is not a deformation: the whole mesh again.
  apply_line(session, R"({"ev":"cmd","name":"undo"})");
  render(session, settings);
  EXPECT_TRUE(renderer_.last_stats().full_upload);
}

TEST_F(RenderTest, ACancelledDeformationRestoresTheDrawingBitForBit) {
  sculpt::Session session;
  start_deformable_sphere(session);
  RenderSettings settings = test_settings();
  settings.show_selection = false;
  const Image before = render(session, settings);
  deform(session, 0.4);
  EXPECT_FALSE(same_pixels(before, render(session, settings)));
  apply_line(session, R"({"ev":"cmd","name":"cancel"})");
  const Image after = render(session, settings);
  EXPECT_FALSE(renderer_.last_stats().full_upload);
  EXPECT_TRUE(same_pixels(before, after));
}

TEST_F(RenderTest, ANewMeshIsUploadedWhole) {
  sculpt::Session session;
  start_deformable_sphere(session);
  render(session, test_settings());
  apply_line(session, R"({"ev":"cmd","name":"primitive","shape":"cube","segments":3})");
  const Image image = render(session, test_settings());
  EXPECT_TRUE(renderer_.last_stats().full_upload);
  EXPECT_EQ(renderer_.last_stats().uploaded_bytes, session.mesh().n_vertices() * kBytesPerVertex);
  EXPECT_EQ(renderer_.last_stats().triangles, 2 * session.mesh().n_faces());  // quads, as fans
}

}  // namespace
}  // namespace ballmouse::app
