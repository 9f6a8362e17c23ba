// How a sweep selects (mode, see-through, cursor radius) and the mirror plane that deformations
// follow.
#include <cmath>

#include "host/app/ui/ui_parts.h"

namespace ballmouse::app {
namespace {

using sculpt::SweepMode;

constexpr float kMinRadius = 0.5f;  // pixels, as the sweep command accepts
constexpr float kMaxRadius = 200.0f;

void draw_sweep_settings(const sculpt::SweepSettings& sweep, UiRequests& requests) {
  ImGui::TextUnformatted("Sweep");
  const struct {
    SweepMode mode;
    const char* name;
  } modes[] = {
      {SweepMode::add, "add"}, {SweepMode::remove, "remove"}, {SweepMode::toggle, "toggle"}};
  for (const auto& [mode, name] : modes) {
    ImGui::SameLine();
    if (ImGui::RadioButton(name, sweep.mode == mode) && sweep.mode != mode)
      send_command(requests, "sweep", {{"mode", name}});
  }
  bool see_through = !sweep.visible_only;
  if (ImGui::Checkbox("See-through (back faces too)", &see_through))
    send_command(requests, "sweep", {{"visibility", see_through ? "see-through" : "visible-only"}});
  float radius = static_cast<float>(sweep.radius);
  if (ImGui::SliderFloat("Radius (px)", &radius, kMinRadius, kMaxRadius, "%.1f",
                         ImGuiSliderFlags_Logarithmic | ImGuiSliderFlags_AlwaysClamp))
    send_command(requests, "sweep", {{"radius", radius}});
}

// "x", "y", "z", "none", or empty for a plane given by another normal.
std::string mirror_axis(const std::optional<sculpt::MirrorPlane>& plane) {
  if (!plane) return "none";
  const char* axes[] = {"x", "y", "z"};
  for (int axis = 0; axis < 3; ++axis) {
    glm::dvec3 unit(0.0);
    unit[axis] = 1.0;
    if (plane->normal == unit) return axes[axis];
  }
  return {};
}

void draw_mirror(const sculpt::Session& session, UiRequests& requests) {
  const std::string current = mirror_axis(session.mirror());
  ImGui::TextUnformatted("Mirror");
  for (const char* axis : {"none", "x", "y", "z"}) {
    ImGui::SameLine();
    if (ImGui::RadioButton(axis, current == axis) && current != axis)
      send_command(requests, "mirror",
                   {{"axis", axis}, {"offset", session.mirror() ? session.mirror()->offset : 0.0}});
  }
  if (current.empty()) {
    const glm::dvec3 n = session.mirror()->normal;
    ImGui::Text("plane normal (%.2f, %.2f, %.2f)", n.x, n.y, n.z);
  }
}

}  // namespace

void draw_selection_settings(const UiInputs& inputs, UiRequests& requests) {
  draw_sweep_settings(inputs.session.sweep_settings(), requests);
  draw_mirror(inputs.session, requests);
}

}  // namespace ballmouse::app
