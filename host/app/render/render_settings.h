// How the 3D view is drawn: the session's view settings (cmd view) and the colours, which are
// the program's own. Apart from the renderer, so that the interface that edits them needs no
// OpenGL header.
#pragma once

#include <glm/vec3.hpp>

#include "host/sculpt/view_settings.h"

namespace ballmouse::app {

using sculpt::Lighting;
using sculpt::Shading;
using sculpt::StereoMode;

// The colours, which are the program's own, not the document's.
struct RenderColours {
  glm::vec3 background{0.16f, 0.17f, 0.19f};
  glm::vec3 object_colour{0.80f, 0.72f, 0.64f};
  glm::vec3 selection_colour{1.0f, 0.5f, 0.0f};  // drawn unlit, so pixels show it exactly
  glm::vec3 wireframe_colour{0.08f, 0.08f, 0.10f};
};

struct RenderSettings : sculpt::ViewSettings, RenderColours {};

}  // namespace ballmouse::app
