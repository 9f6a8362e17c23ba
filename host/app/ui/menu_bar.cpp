// The main menu bar: the file actions, edit commands and which panels are shown, each with its
// shortcut beside it.
#include "host/app/ui/ui_parts.h"

namespace ballmouse::app {
namespace {

void draw_file_menu(UiState& state, UiRequests& requests) {
  if (!ImGui::BeginMenu("File")) return;
  if (ImGui::MenuItem("Path field", "Ctrl+L")) state.focus_path_field = true;
  if (ImGui::MenuItem("Open", "Ctrl+O")) request_mesh_path(state, requests.open);
  if (ImGui::MenuItem("Save", "Ctrl+S")) request_mesh_path(state, requests.save);
  ImGui::Separator();
  if (ImGui::MenuItem("Quit", "Ctrl+Q")) requests.quit = true;
  ImGui::EndMenu();
}

void draw_edit_menu(const sculpt::Session& session, UiRequests& requests) {
  if (!ImGui::BeginMenu("Edit")) return;
  if (ImGui::MenuItem("Undo", "Ctrl+Z", false, session.history().can_undo()))
    send_command(requests, "undo");
  if (ImGui::MenuItem("Redo", "Ctrl+Y", false, session.history().can_redo()))
    send_command(requests, "redo");
  ImGui::Separator();
  if (ImGui::MenuItem("Select all", "Ctrl+A")) send_command(requests, "select-all");
  if (ImGui::MenuItem("Select none", "Alt+A")) send_command(requests, "select-none");
  if (ImGui::MenuItem("Invert selection", "Ctrl+I")) send_command(requests, "select-invert");
  if (ImGui::MenuItem("Delete", "Delete")) send_command(requests, "delete");
  ImGui::EndMenu();
}

void draw_window_menu(UiState& state) {
  if (!ImGui::BeginMenu("Windows")) return;
  ImGui::MenuItem("Device", nullptr, &state.show_device_panel);
  ImGui::MenuItem("Button bindings", nullptr, &state.show_bindings);
  ImGui::MenuItem("History", nullptr, &state.show_history);
  ImGui::MenuItem("Frame stats", "F2", &state.show_stats);
  ImGui::MenuItem("Help", "F1", &state.show_help);
  ImGui::EndMenu();
}

}  // namespace

void draw_menu_bar(const UiInputs& inputs, UiState& state, UiRequests& requests) {
  if (!ImGui::BeginMainMenuBar()) return;
  draw_file_menu(state, requests);
  draw_edit_menu(inputs.session, requests);
  draw_window_menu(state);
  ImGui::EndMainMenuBar();
}

}  // namespace ballmouse::app
