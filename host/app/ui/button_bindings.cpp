// What each device button does (cmd bind-button). The row of a held button lights up, so the
// user finds a button by pressing it.
#include <algorithm>
#include <array>
#include <string>

#include "host/app/ui/ui_parts.h"

namespace ballmouse::app {
namespace {

using sculpt::ButtonAction;

struct ActionEntry {
  ButtonAction action;
  const char* name;  // the bind-button command's spelling
};

constexpr std::array<ActionEntry, 8> kActions = {{
    {ButtonAction::none, "none"},
    {ButtonAction::dominant_axis, "dominant-axis"},
    {ButtonAction::translation_lock, "translation-lock"},
    {ButtonAction::rotation_lock, "rotation-lock"},
    {ButtonAction::reset_view, "reset-view"},
    {ButtonAction::commit, "commit"},
    {ButtonAction::undo, "undo"},
    {ButtonAction::redo, "redo"},
}};

constexpr int kUnknownDeviceButtons = 8;  // shown when the device does not say how many

const char* action_name(ButtonAction action) {
  for (const ActionEntry& entry : kActions)
    if (entry.action == action) return entry.name;
  return "none";
}

void draw_binding_rows(const UiInputs& inputs, UiRequests& requests) {
  const auto& bound = inputs.session.button_actions();
  const int count = std::clamp(
      inputs.device.button_count > 0 ? inputs.device.button_count : kUnknownDeviceButtons, 1,
      static_cast<int>(bound.size()));
  for (int n = 1; n <= count; ++n) {
    const ButtonAction current = bound[static_cast<size_t>(n - 1)];
    const bool held = ((inputs.device.buttons >> (n - 1)) & 1u) != 0;
    const std::string label = "Button " + std::to_string(n);
    if (held) ImGui::PushStyleColor(ImGuiCol_Text, ImGui::GetColorU32(ImGuiCol_PlotHistogram));
    if (ImGui::BeginCombo(label.c_str(), action_name(current), ImGuiComboFlags_HeightLargest)) {
      for (const ActionEntry& entry : kActions)
        if (ImGui::Selectable(entry.name, entry.action == current) && entry.action != current)
          send_command(requests, "bind-button", {{"button", n}, {"action", entry.name}});
      ImGui::EndCombo();
    }
    if (held) ImGui::PopStyleColor();
  }
}

}  // namespace

void draw_button_bindings(const UiInputs& inputs, UiState& state, UiRequests& requests) {
  if (begin_panel("Button bindings", ImVec2(296.0f, 28.0f), 300.0f, &state.show_bindings)) {
    ImGui::TextDisabled("press a device button to find its row");
    draw_binding_rows(inputs, requests);
  }
  ImGui::End();
}

}  // namespace ballmouse::app
