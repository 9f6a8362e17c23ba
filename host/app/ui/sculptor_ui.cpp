#include "host/app/ui/sculptor_ui.h"

#include <imgui.h>
#include <imgui_internal.h>

#include "host/app/ui/ui_parts.h"

namespace ballmouse::app {

void draw_sculptor_ui(const UiInputs& inputs, UiState& state, UiRequests& requests) {
  // Read before any widget of this frame can take the keyboard: io.WantCaptureKeyboard was
  // settled by NewFrame from the widgets of the last frame.
  handle_shortcuts(inputs, state, requests);
  track_selection_order(inputs.session, state);

  draw_menu_bar(inputs, state, requests);
  draw_tool_palette(inputs, state, requests);
  draw_file_panel(inputs, state, requests);
  draw_view_panel(inputs, state, requests);
  draw_navigation_panel(inputs, requests);
  if (state.show_device_panel) draw_device_panel(inputs, state);
  if (state.show_bindings) draw_button_bindings(inputs, state, requests);
  if (state.show_history) draw_history_panel(inputs, state, requests);
  if (state.show_stats) draw_stats_overlay(inputs, state);
  const bool status_seen = !state.status.empty() && state.status == state.status_shown;
  draw_status_line(state);
  if (state.show_help) draw_help_overlay(state);
  // The user's next change to the document answers the message that was shown.
  if (status_seen && !requests.events.empty()) clear_status(state);
}

bool ui_takes_mouse_at(glm::dvec2 position) {
  const ImGuiContext& context = *GImGui;
  if (!context.OpenPopupStack.empty()) return true;
  const ImGuiIO& io = context.IO;
  for (size_t button = 0; button < IM_ARRAYSIZE(io.MouseDown); ++button)
    if (io.MouseDown[button] && io.MouseDownOwned[button]) return true;
  // ImGui's own hover test, at this position rather than where the pointer was at the last
  // frame: a press that arrives with the pointer, in the same poll, must not reach the view.
  const ImVec2 point(static_cast<float>(position.x), static_cast<float>(position.y));
  constexpr ImGuiWindowFlags kFixedSize =
      ImGuiWindowFlags_ChildWindow | ImGuiWindowFlags_AlwaysAutoResize | ImGuiWindowFlags_NoResize;
  for (const ImGuiWindow* window : context.Windows) {
    if (!window->Active || window->Hidden || (window->Flags & ImGuiWindowFlags_NoMouseInputs))
      continue;
    // A resizable window is grabbed a little outside its edges too.
    const bool resizable = (window->Flags & kFixedSize) == 0 && io.ConfigWindowsResizeFromEdges;
    ImRect bounds = window->OuterRectClipped;
    bounds.Expand(resizable ? context.WindowsHoverPadding : context.Style.TouchExtraPadding);
    if (bounds.Contains(point)) return true;
  }
  return false;
}

bool ui_wants_keyboard() {
  return ImGui::GetIO().WantCaptureKeyboard;
}

}  // namespace ballmouse::app
