// Frame time of the 3D view while a deformation runs: every frame the offset changes, the
// core moves the vertices, the renderer uploads the changed ranges and draws, and the frame is
// swapped and finished, in a 1280x720 window. The icosphere has about 100k or 1M triangles;
// the deformation pulls a cap of a tenth of its vertices. Each run also draws the same triangles
// through a minimal shader, what llvmpipe can draw at all, and reports our frame against it.
//
//   xvfb-run -a -s '-screen 0 1280x720x24' build/bench/render_bench
#include <epoxy/gl.h>
// GLFW after epoxy, which must come before any other GL header.
#include <GLFW/glfw3.h>
#include <benchmark/benchmark.h>

#include <chrono>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "host/app/render/gl_program.h"
#include "host/app/render/mesh_buffers.h"
#include "host/app/render/scene_renderer.h"
#include "host/app/render/view_matrices.h"
#include "host/sculpt/session.h"
#include "host/sculpt/session_event.h"

namespace ballmouse::app {
namespace {

constexpr int kWidth = 1280;
constexpr int kHeight = 720;

GLFWwindow* window() {
  static GLFWwindow* created = [] {
    if (glfwInit() != GLFW_TRUE) {
      std::fprintf(stderr, "render_bench: no display (run it under xvfb-run)\n");
      std::exit(1);
    }
    glfwWindowHint(GLFW_VISIBLE, GLFW_FALSE);
    glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 3);
    glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 3);
    glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
    glfwWindowHint(GLFW_OPENGL_FORWARD_COMPAT, GLFW_TRUE);
    GLFWwindow* made = glfwCreateWindow(kWidth, kHeight, "render bench", nullptr, nullptr);
    if (made == nullptr) {
      std::fprintf(stderr, "render_bench: no OpenGL 3.3 core context\n");
      std::exit(1);
    }
    glfwMakeContextCurrent(made);
    glfwSwapInterval(0);
    return made;
  }();
  return created;
}

void apply_line(sculpt::Session& session, const std::string& line) {
  sculpt::SessionEvent event;
  if (!sculpt::parse_session_event(line, event).empty() ||
      session.apply(event).kind != sculpt::ApplyResult::Kind::done) {
    std::fprintf(stderr, "render_bench: %s failed\n", line.c_str());
    std::exit(1);
  }
}

// A 1280x720 view of an icosphere of frequency f (20 f^2 triangles).
void start_sphere(sculpt::Session& session, int64_t frequency) {
  apply_line(session, R"({"ev":"viewport","w":1280,"h":720})");
  apply_line(session, R"({"ev":"cmd","name":"primitive","shape":"icosphere","frequency":)" +
                          std::to_string(frequency) + "}");
}

// What llvmpipe can draw at all: the same triangles, uploaded once into buffers of their own,
// through a shader that only transforms and paints, with the same depth test and swap.
constexpr const char* kReferenceVertexShader = R"(#version 330 core
layout(location = 0) in vec3 position;
uniform mat4 model_to_clip;
void main() { gl_Position = model_to_clip * vec4(position, 1.0); }
)";
constexpr const char* kReferenceFragmentShader = R"(#version 330 core
out vec4 colour;
void main() { colour = vec4(0.8, 0.72, 0.64, 1.0); }
)";

// Milliseconds per reference frame of the session's mesh as it is now, over the given frames.
double reference_frame_ms(const sculpt::Session& session, GLFWwindow* context, size_t frames,
                          benchmark::State& state) {
  std::string error;
  const GLuint program =
      link_program("reference", kReferenceVertexShader, kReferenceFragmentShader, error);
  if (program == 0) {
    state.SkipWithError(error.c_str());
    return 0.0;
  }
  MeshBuffers buffers;
  RenderStats ignored;
  buffers.update(session, ignored);
  const glm::mat4 model_to_clip(centre_view(session.chain()).model_to_clip());
  glUseProgram(program);
  glUniformMatrix4fv(glGetUniformLocation(program, "model_to_clip"), 1, GL_FALSE,
                     &model_to_clip[0][0]);
  glViewport(0, 0, kWidth, kHeight);
  glEnable(GL_DEPTH_TEST);
  glFinish();
  const auto start = std::chrono::steady_clock::now();
  for (size_t frame = 0; frame < frames; ++frame) {
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    buffers.draw_triangles();
    glfwSwapBuffers(context);
    glFinish();
  }
  const std::chrono::duration<double, std::milli> took = std::chrono::steady_clock::now() - start;
  glDisable(GL_DEPTH_TEST);
  glUseProgram(0);
  glDeleteProgram(program);
  return took.count() / static_cast<double>(frames);
}

bool start_renderer(SceneRenderer& renderer, benchmark::State& state) {
  std::string error;
  if (renderer.initialize(error)) return true;
  state.SkipWithError(error.c_str());
  return false;
}

// The frame: a new offset, the core moving the vertices, the partial upload, draw and swap.
void FrameWhileDeforming(benchmark::State& state) {
  GLFWwindow* context = window();
  sculpt::Session session;
  start_sphere(session, state.range(0));
  const sculpt::Point* points = session.mesh().points();
  std::string cap;
  uint32_t apex = 0;
  for (uint32_t v = 0; v < session.mesh().n_vertices(); ++v) {
    if (points[v][2] > 0.8f) cap += (cap.empty() ? "" : ",") + std::to_string(v);
    if (points[v][2] > points[apex][2]) apex = v;
  }
  apply_line(session, R"({"ev":"cmd","name":"select","vertices":[)" + cap + "]}");
  SceneRenderer renderer;
  if (!start_renderer(renderer, state)) return;
  const RenderSettings settings;
  renderer.draw(session, settings, 0, 0, kWidth, kHeight);
  glFinish();

  size_t frames = 0;
  size_t uploaded = 0;
  double frame_seconds = 0.0;  // the whole frame, swap and finish included
  double core_seconds = 0.0;   // the session moving the vertices
  double draw_seconds = 0.0;   // uploads and issuing the draw calls, before the swap
  for (auto _ : state) {
    ++frames;
    const double pull = 0.3 * static_cast<double>(frames % 20) / 20.0;
    const auto start = std::chrono::steady_clock::now();
    apply_line(session, R"({"ev":"cmd","name":"deform","apex":)" + std::to_string(apex) +
                            R"(,"offset":[0,0,)" + std::to_string(pull) + "]}");
    const auto applied = std::chrono::steady_clock::now();
    renderer.draw(session, settings, 0, 0, kWidth, kHeight);
    const auto drawn = std::chrono::steady_clock::now();
    core_seconds += std::chrono::duration<double>(applied - start).count();
    draw_seconds += std::chrono::duration<double>(drawn - applied).count();
    glfwSwapBuffers(context);
    glFinish();
    frame_seconds +=
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    uploaded += renderer.last_stats().uploaded_bytes;
  }
  const double reference_ms = reference_frame_ms(session, context, frames, state);
  const auto per_frame = [&](double total) { return total / static_cast<double>(frames); };
  state.counters["triangles"] = static_cast<double>(renderer.last_stats().triangles);
  state.counters["moved"] = static_cast<double>(session.deformation()->moved.size());
  state.counters["core_ms"] = 1e3 * per_frame(core_seconds);
  state.counters["draw_call_ms"] = 1e3 * per_frame(draw_seconds);
  state.counters["upload_MB_per_frame"] = per_frame(static_cast<double>(uploaded)) / 1e6;
  // The reference's frame time over ours: at least 0.8 is the goal (issue 15).
  state.counters["reference_ms"] = reference_ms;
  state.counters["of_reference"] = reference_ms / (1e3 * per_frame(frame_seconds));
}
BENCHMARK(FrameWhileDeforming)
    ->Arg(71)
    ->Arg(224)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->MinTime(3.0);

// The same sphere drawn again without any change, nothing selected: the draw alone, for
// comparison.
void FrameStill(benchmark::State& state) {
  GLFWwindow* context = window();
  sculpt::Session session;
  start_sphere(session, state.range(0));
  SceneRenderer renderer;
  if (!start_renderer(renderer, state)) return;
  const RenderSettings settings;
  for (auto _ : state) {
    renderer.draw(session, settings, 0, 0, kWidth, kHeight);
    glfwSwapBuffers(context);
    glFinish();
  }
  state.counters["triangles"] = static_cast<double>(renderer.last_stats().triangles);
}
BENCHMARK(FrameStill)
    ->Arg(71)
    ->Arg(224)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->MinTime(2.0);

}  // namespace
}  // namespace ballmouse::app

BENCHMARK_MAIN();
