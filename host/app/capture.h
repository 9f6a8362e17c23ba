// Pictures of the 3D view without the interface: a screenshot, and a turntable (the object
// turning once about the vertical axis through the centre of rotation, one PNG per step).
#pragma once

#include <filesystem>
#include <string>

#include "host/app/render/scene_renderer.h"
#include "host/app/sculptor_options.h"
#include "host/sculpt/session.h"

namespace ballmouse::app {

/// Draws the view into the bound framebuffer (size in framebuffer pixels) and writes it.
///
/// @param[out] error  why the file could not be written
bool write_screenshot(SceneRenderer& renderer, const sculpt::Session& session,
                      const RenderSettings& settings, const WindowSize& size,
                      const std::filesystem::path& path, std::string& error);

/// Writes folder/turntable_0000.png and on, turning a copy of the session, so the document and
/// its history are untouched.
bool write_turntable(SceneRenderer& renderer, const sculpt::Session& session,
                     const RenderSettings& settings, const WindowSize& size,
                     const std::filesystem::path& folder, int frames, std::string& error);

}  // namespace ballmouse::app
