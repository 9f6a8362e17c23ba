// Shared by the renderer's pixel tests: a hidden GLFW window whose OpenGL 3.3 core context
// draws into an offscreen framebuffer of a known size, sessions driven by log lines, and
// questions asked of the pixels read back.
#pragma once

#include <epoxy/gl.h>
// GLFW after epoxy, which must come before any other GL header.
#include <GLFW/glfw3.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <glm/glm.hpp>
#include <string>
#include <vector>

#include "host/app/render/framebuffer_image.h"
#include "host/app/render/scene_renderer.h"
#include "host/sculpt/session.h"
#include "host/sculpt/session_event.h"

namespace ballmouse::app::testing {

inline constexpr int kWidth = 320;
inline constexpr int kHeight = 240;

// Black, so that any lit pixel of the object differs from it.
inline RenderSettings test_settings() {
  RenderSettings settings;
  settings.background = glm::vec3(0.0f);
  settings.show_pivot = false;
  return settings;
}

inline void apply_line(sculpt::Session& session, const std::string& line) {
  sculpt::SessionEvent event;
  const std::string error = sculpt::parse_session_event(line, event);
  ASSERT_TRUE(error.empty()) << line << ": " << error;
  const sculpt::ApplyResult result = session.apply(event);
  ASSERT_EQ(result.kind, sculpt::ApplyResult::Kind::done) << line << ": " << result.message;
}

// A session whose view is the test framebuffer's size, holding the primitive of one log line.
inline void start_session(sculpt::Session& session, const std::string& primitive_line) {
  apply_line(session, R"({"ev":"viewport","w":)" + std::to_string(kWidth) + R"(,"h":)" +
                          std::to_string(kHeight) + "}");
  apply_line(session, primitive_line);
}

inline glm::dvec3 position(const sculpt::Session& session, uint32_t vertex) {
  const sculpt::Point& p = session.mesh().points()[vertex];
  return {p[0], p[1], p[2]};
}

// Where the core says a vertex is on screen (window pixels, origin at the top-left).
inline sculpt::WindowPoint on_screen(const sculpt::Session& session, uint32_t vertex) {
  const sculpt::TransformChain& chain = session.chain();
  return sculpt::project_to_window(chain.model_to_clip(), chain.viewport,
                                   position(session, vertex));
}

// The vertex's normal in eye coordinates points toward the eye.
inline bool faces_eye(const sculpt::Session& session, uint32_t vertex, double at_least) {
  const sculpt::TransformChain& chain = session.chain();
  const glm::dvec3 p(chain.model_to_eye() * glm::dvec4(position(session, vertex), 1.0));
  const sculpt::Normal& n = session.mesh().vertex_normals()[vertex];
  const glm::dvec3 normal =
      glm::normalize(glm::dmat3(glm::transpose(glm::inverse(chain.model_to_eye()))) *
                     glm::dvec3(n[0], n[1], n[2]));
  return glm::dot(normal, -glm::normalize(p)) >= at_least;
}

struct Rgb {
  int r;
  int g;
  int b;
};

inline Rgb pixel(const Image& image, int x, int y) {
  const uint8_t* p = &image.rgba[(static_cast<size_t>(y) * image.width + x) * 4];
  return {p[0], p[1], p[2]};
}

inline Rgb as_rgb(const glm::vec3& colour) {
  return {static_cast<int>(std::lround(colour.r * 255)),
          static_cast<int>(std::lround(colour.g * 255)),
          static_cast<int>(std::lround(colour.b * 255))};
}

inline bool near(const Rgb& a, const Rgb& b, int tolerance = 2) {
  return std::abs(a.r - b.r) <= tolerance && std::abs(a.g - b.g) <= tolerance &&
         std::abs(a.b - b.b) <= tolerance;
}

// The pixel at a window point (pixel centres at half-integers).
inline Rgb pixel_at(const Image& image, const glm::dvec2& window) {
  return pixel(image, static_cast<int>(std::floor(window.x)),
               static_cast<int>(std::floor(window.y)));
}

// Inclusive pixel bounds of what a predicate accepts; empty when min_x > max_x.
struct Bounds {
  int min_x = 1 << 30;
  int max_x = -1;
  int min_y = 1 << 30;
  int max_y = -1;

  bool empty() const { return min_x > max_x; }
  double centre_x() const { return 0.5 * (min_x + max_x); }
};

template <typename Accept>
Bounds bounds_of(const Image& image, Accept accept, int first_column = 0, int end_column = -1) {
  Bounds bounds;
  const int end = end_column < 0 ? image.width : end_column;
  for (int y = 0; y < image.height; ++y) {
    for (int x = first_column; x < end; ++x) {
      if (!accept(pixel(image, x, y))) continue;
      bounds.min_x = std::min(bounds.min_x, x);
      bounds.max_x = std::max(bounds.max_x, x);
      bounds.min_y = std::min(bounds.min_y, y);
      bounds.max_y = std::max(bounds.max_y, y);
    }
  }
  return bounds;
}

inline bool lit(const Rgb& p) {
  return p.r + p.g + p.b > 12;
}

// The projected vertices' extent: for a convex mesh, its silhouette's.
struct WindowBox {
  glm::dvec2 min{1e30};
  glm::dvec2 max{-1e30};
};

inline WindowBox projected_box(const sculpt::Session& session) {
  WindowBox box;
  for (uint32_t v = 0; v < session.mesh().n_vertices(); ++v) {
    const glm::dvec2 p = on_screen(session, v).position;
    box.min = glm::min(box.min, p);
    box.max = glm::max(box.max, p);
  }
  return box;
}

// A hidden window's GL context drawing into a kWidth x kHeight offscreen framebuffer.
class RenderTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    ASSERT_EQ(glfwInit(), GLFW_TRUE) << "no display: run the render tests under xvfb-run";
    glfwWindowHint(GLFW_VISIBLE, GLFW_FALSE);
    glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 3);
    glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 3);
    glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
    glfwWindowHint(GLFW_OPENGL_FORWARD_COMPAT, GLFW_TRUE);
    window_ = glfwCreateWindow(kWidth, kHeight, "render test", nullptr, nullptr);
    ASSERT_NE(window_, nullptr) << "no OpenGL 3.3 core context";
    glfwMakeContextCurrent(window_);
  }

  static void TearDownTestSuite() {
    glfwDestroyWindow(window_);
    window_ = nullptr;
    glfwTerminate();
  }

  void SetUp() override {
    ASSERT_NE(window_, nullptr);
    glGenFramebuffers(1, &framebuffer_);
    glGenRenderbuffers(2, renderbuffers_);
    glBindRenderbuffer(GL_RENDERBUFFER, renderbuffers_[0]);
    glRenderbufferStorage(GL_RENDERBUFFER, GL_RGBA8, kWidth, kHeight);
    glBindRenderbuffer(GL_RENDERBUFFER, renderbuffers_[1]);
    glRenderbufferStorage(GL_RENDERBUFFER, GL_DEPTH_COMPONENT24, kWidth, kHeight);
    glBindFramebuffer(GL_FRAMEBUFFER, framebuffer_);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER,
                              renderbuffers_[0]);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER,
                              renderbuffers_[1]);
    ASSERT_EQ(glCheckFramebufferStatus(GL_FRAMEBUFFER), GLenum(GL_FRAMEBUFFER_COMPLETE));
    std::string error;
    ASSERT_TRUE(renderer_.initialize(error)) << error;
  }

  void TearDown() override {
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    glDeleteRenderbuffers(2, renderbuffers_);
    glDeleteFramebuffers(1, &framebuffer_);
  }

  Image render(const sculpt::Session& session, const RenderSettings& settings) {
    return render_with(renderer_, session, settings);
  }

  Image render_with(SceneRenderer& renderer, const sculpt::Session& session,
                    const RenderSettings& settings) {
    glBindFramebuffer(GL_FRAMEBUFFER, framebuffer_);
    renderer.draw(session, settings, 0, 0, kWidth, kHeight);
    glFinish();
    EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
    return read_framebuffer(0, 0, kWidth, kHeight);
  }

  // Fills the framebuffer with `around`, then draws into the region only.
  Image render_into(const sculpt::Session& session, const RenderSettings& settings, int x, int y,
                    int width, int height, const glm::vec3& around) {
    glBindFramebuffer(GL_FRAMEBUFFER, framebuffer_);
    glClearColor(around.r, around.g, around.b, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    renderer_.draw(session, settings, x, y, width, height);
    glFinish();
    EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
    return read_framebuffer(0, 0, kWidth, kHeight);
  }

  SceneRenderer renderer_;

 private:
  static inline GLFWwindow* window_ = nullptr;
  GLuint framebuffer_ = 0;
  GLuint renderbuffers_[2] = {0, 0};
};

}  // namespace ballmouse::app::testing
