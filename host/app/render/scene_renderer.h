// Draws a sculpt session's 3D view with OpenGL 3.3 core: the mesh (smooth or flat shading, a
// headlight or a matcap), the wireframe overlay, the selection, the apex and the region a
// deformation reaches, the create tool's reference line, and the centre of rotation; mono or
// stereo (anaglyph red/cyan, side by side). The GL buffers mirror the session's mesh and are
// brought up to date at each draw; while a deformation runs only its changed vertex ranges are
// uploaded.
#pragma once

#include <cstddef>
#include <cstdint>
#include <glm/glm.hpp>
#include <memory>
#include <string>

#include "host/app/render/render_settings.h"
#include "host/sculpt/session.h"

namespace ballmouse::app {

// What the last draw() did, for the frame-time overlay and for tests of partial uploads.
struct RenderStats {
  size_t triangles = 0;
  size_t uploaded_bytes = 0;  // vertex data sent to the GPU by this draw
  bool full_upload = false;   // the whole mesh was (re)uploaded
};

class SceneRenderer {
 public:
  SceneRenderer();
  ~SceneRenderer();
  SceneRenderer(const SceneRenderer&) = delete;
  SceneRenderer& operator=(const SceneRenderer&) = delete;

  /// Compiles the shaders and creates the buffers. Needs a current OpenGL 3.3 (or later) core
  /// context; the one context must stay current for every later call.
  ///
  /// @param[out] error  why it failed (GL version, shader log)
  /// @return whether the renderer can draw
  bool initialize(std::string& error);

  /// Draws the session's view into the bound framebuffer's region (x, y, width, height in
  /// framebuffer pixels, origin at the bottom-left as in glViewport), with the session's own
  /// transformation chain. Clears that region first.
  void draw(const sculpt::Session& session, const RenderSettings& settings, int x, int y, int width,
            int height);

  const RenderStats& last_stats() const { return stats_; }

 private:
  struct State;
  std::unique_ptr<State> state_;
  RenderStats stats_;
};

}  // namespace ballmouse::app
