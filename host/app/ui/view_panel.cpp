// How the 3D view is drawn: projection and field of view (the document's transformation chain),
// shading, lighting, overlays and stereo (the session's view settings), each change sent to the
// session as a command so a log replays the look; only the background is the program's own.
#include <glm/glm.hpp>

#include "host/app/ui/ui_parts.h"

namespace ballmouse::app {
namespace {

constexpr float kMinFov = 10.0f;  // degrees
constexpr float kMaxFov = 120.0f;
constexpr float kMaxEyeSeparation = 0.3f;  // eye units

void draw_projection(const sculpt::Session& session, UiRequests& requests) {
  const sculpt::Projection& projection = session.chain().projection;
  const bool perspective = projection.kind == sculpt::ProjectionKind::perspective;
  if (ImGui::RadioButton("Perspective", perspective) && !perspective)
    send_command(requests, "projection", {{"kind", "perspective"}});
  ImGui::SameLine();
  if (ImGui::RadioButton("Orthographic", !perspective) && perspective)
    send_command(requests, "projection", {{"kind", "orthographic"}});
  ImGui::BeginDisabled(!perspective);
  float fov = static_cast<float>(glm::degrees(projection.vertical_fov));
  if (ImGui::SliderFloat("Field of view", &fov, kMinFov, kMaxFov, "%.0f deg",
                         ImGuiSliderFlags_AlwaysClamp))
    send_command(requests, "projection", {{"fov", fov}});
  ImGui::EndDisabled();
}

// A radio button that sends cmd view with key set to spelling when picked.
template <typename T>
void view_choice(UiRequests& requests, const char* label, T value, T choice, const char* key,
                 const char* spelling) {
  if (ImGui::RadioButton(label, value == choice) && value != choice)
    send_command(requests, "view", {{key, spelling}});
}

void view_toggle(UiRequests& requests, const char* label, bool value, const char* key) {
  if (ImGui::Checkbox(label, &value)) send_command(requests, "view", {{key, value}});
}

void draw_render_settings(const sculpt::ViewSettings& view, RenderColours& colours,
                          UiRequests& requests) {
  ImGui::TextUnformatted("Shading");
  ImGui::SameLine();
  view_choice(requests, "smooth", view.shading, Shading::smooth, "shading", "smooth");
  ImGui::SameLine();
  view_choice(requests, "flat", view.shading, Shading::flat, "shading", "flat");
  ImGui::TextUnformatted("Light  ");
  ImGui::SameLine();
  view_choice(requests, "headlight", view.lighting, Lighting::headlight, "lighting", "headlight");
  ImGui::SameLine();
  view_choice(requests, "matcap", view.lighting, Lighting::matcap, "lighting", "matcap");
  view_toggle(requests, "Wireframe (W)", view.wireframe, "wireframe");
  view_toggle(requests, "Selection", view.show_selection, "selection");
  ImGui::SameLine();
  view_toggle(requests, "Deformation", view.show_deformation, "deformation");
  ImGui::SameLine();
  view_toggle(requests, "Pivot", view.show_pivot, "pivot");
  ImGui::ColorEdit3("Background", &colours.background.x, ImGuiColorEditFlags_NoInputs);
}

void draw_stereo(const sculpt::ViewSettings& view, UiRequests& requests) {
  ImGui::TextUnformatted("Stereo");
  ImGui::SameLine();
  view_choice(requests, "off", view.stereo, StereoMode::off, "stereo", "off");
  ImGui::SameLine();
  view_choice(requests, "anaglyph", view.stereo, StereoMode::anaglyph, "stereo", "anaglyph");
  ImGui::SameLine();
  view_choice(requests, "side by side", view.stereo, StereoMode::side_by_side, "stereo",
              "side-by-side");
  ImGui::BeginDisabled(view.stereo == StereoMode::off);
  float separation = static_cast<float>(view.eye_separation);
  if (ImGui::SliderFloat("Eye separation", &separation, 0.0f, kMaxEyeSeparation, "%.3f",
                         ImGuiSliderFlags_AlwaysClamp))
    send_command(requests, "view", {{"eye-separation", separation}});
  ImGui::EndDisabled();
}

}  // namespace

void draw_view_panel(const UiInputs& inputs, UiState& state, UiRequests& requests) {
  if (begin_panel("View", PanelEdge::right, 350.0f)) {
    draw_projection(inputs.session, requests);
    draw_render_settings(inputs.session.view(), state.colours, requests);
    draw_stereo(inputs.session.view(), requests);
  }
  ImGui::End();
}

}  // namespace ballmouse::app
