// The keyboard shortcuts. Keys the session handles itself (undo, redo, Enter, Escape, Delete,
// Ctrl+A) go out as key events so that a recorded log replays them the same way; the others as
// the commands or requests they stand for.
#include <GLFW/glfw3.h>

#include <algorithm>

#include "host/app/ui/ui_parts.h"
#include "host/sculpt/falloff.h"

namespace ballmouse::app {
namespace {

using sculpt::kAlt;
using sculpt::kCtrl;
using sculpt::kShift;

void tool(UiRequests& requests, const char* name) {
  send_command(requests, "tool", {{"tool", name}});
}

void element(UiRequests& requests, const char* name) {
  send_command(requests, "element", {{"element", name}});
}

// The falloff `step` places after the current one in kFalloffs, wrapping around.
void cycle_falloff(const sculpt::Session& session, UiRequests& requests, int step) {
  const auto& all = sculpt::kFalloffs;
  const auto at = std::find(all.begin(), all.end(), session.falloff()) - all.begin();
  const auto count = static_cast<long>(all.size());
  const auto next = static_cast<size_t>(((at + step) % count + count) % count);
  send_command(requests, "falloff", {{"falloff", std::string(sculpt::falloff_name(all[next]))}});
}

}  // namespace

const std::vector<Shortcut>& shortcuts() {
  using I = const UiInputs&;
  using S = UiState&;
  using R = UiRequests&;
  static const std::vector<Shortcut> table = {
      {GLFW_KEY_Z, kCtrl, "Ctrl+Z", "undo", [](I, S, R r) { send_key(r, "z", kCtrl); }},
      {GLFW_KEY_Z, kCtrl | kShift, "Ctrl+Shift+Z", "redo",
       [](I, S, R r) { send_key(r, "z", kCtrl | kShift); }},
      {GLFW_KEY_Y, kCtrl, "Ctrl+Y", "redo", [](I, S, R r) { send_key(r, "y", kCtrl); }},
      {GLFW_KEY_ENTER, 0, "Enter", "commit the deformation",
       [](I, S, R r) { send_key(r, "enter"); }},
      {GLFW_KEY_KP_ENTER, 0, "Enter", "commit the deformation",
       [](I, S, R r) { send_key(r, "enter"); }},
      {GLFW_KEY_ESCAPE, 0, "Escape", "cancel deformation or reference line",
       [](I, S s, R r) {
         if (s.show_help)
           s.show_help = false;
         else
           send_key(r, "escape");
       }},
      {GLFW_KEY_DELETE, 0, "Delete", "delete the selection",
       [](I, S, R r) { send_key(r, "delete"); }},
      {GLFW_KEY_A, kCtrl, "Ctrl+A", "select all", [](I, S, R r) { send_key(r, "a", kCtrl); }},
      {GLFW_KEY_A, kAlt, "Alt+A", "select none", [](I, S, R r) { send_command(r, "select-none"); }},
      {GLFW_KEY_I, kCtrl, "Ctrl+I", "invert the selection",
       [](I, S, R r) { send_command(r, "select-invert"); }},
      {GLFW_KEY_EQUAL, 0, "= or +", "grow the selection",
       [](I, S, R r) { send_command(r, "select-grow"); }},
      {GLFW_KEY_KP_ADD, 0, "= or +", "grow the selection",
       [](I, S, R r) { send_command(r, "select-grow"); }},
      {GLFW_KEY_MINUS, 0, "-", "shrink the selection",
       [](I, S, R r) { send_command(r, "select-shrink"); }},
      {GLFW_KEY_KP_SUBTRACT, 0, "-", "shrink the selection",
       [](I, S, R r) { send_command(r, "select-shrink"); }},
      {GLFW_KEY_N, 0, "N", "navigate tool", [](I, S, R r) { tool(r, "navigate"); }},
      {GLFW_KEY_C, 0, "C", "create-vertex tool", [](I, S, R r) { tool(r, "create"); }},
      {GLFW_KEY_S, 0, "S", "select tool", [](I, S, R r) { tool(r, "select"); }},
      {GLFW_KEY_D, 0, "D", "deform tool", [](I, S, R r) { tool(r, "deform"); }},
      {GLFW_KEY_P, 0, "P", "move the centre of rotation", [](I, S, R r) { tool(r, "pivot"); }},
      {GLFW_KEY_1, 0, "1", "work on vertices", [](I, S, R r) { element(r, "vertex"); }},
      {GLFW_KEY_2, 0, "2", "work on edges", [](I, S, R r) { element(r, "edge"); }},
      {GLFW_KEY_3, 0, "3", "work on faces", [](I, S, R r) { element(r, "face"); }},
      {GLFW_KEY_F, 0, "F", "next decay function",
       [](I i, S, R r) { cycle_falloff(i.session, r, 1); }},
      {GLFW_KEY_F, kShift, "Shift+F", "previous decay function",
       [](I i, S, R r) { cycle_falloff(i.session, r, -1); }},
      {GLFW_KEY_HOME, 0, "Home", "reset the view",
       [](I, S, R r) { send_command(r, "reset-view"); }},
      {GLFW_KEY_W, 0, "W", "wireframe on or off",
       [](I i, S, R r) {
         send_command(r, "view", {{"wireframe", !i.session.view().wireframe}});
       }},
      {GLFW_KEY_O, kCtrl, "Ctrl+O", "open the path field's mesh",
       [](I, S s, R r) { request_mesh_path(s, r.open); }},
      {GLFW_KEY_S, kCtrl, "Ctrl+S", "save to the path field",
       [](I, S s, R r) { request_mesh_path(s, r.save); }},
      {GLFW_KEY_L, kCtrl, "Ctrl+L", "type in the path field",
       [](I, S s, R) { s.focus_path_field = true; }},
      {GLFW_KEY_F1, 0, "F1 or ?", "this help", [](I, S s, R) { s.show_help = !s.show_help; }},
      {GLFW_KEY_F2, 0, "F2", "frame time and input latency",
       [](I, S s, R) { s.show_stats = !s.show_stats; }},
      {GLFW_KEY_Q, kCtrl, "Ctrl+Q", "quit", [](I, S, R r) { r.quit = true; }},
  };
  return table;
}

void handle_shortcuts(const UiInputs& inputs, UiState& state, UiRequests& requests) {
  const ImGuiIO& io = ImGui::GetIO();
  if (io.WantCaptureKeyboard) return;
  // Each press with the modifiers it came with: ImGui's key state of this frame misses a chord
  // typed within one frame (Ctrl down, A down and up, Ctrl up).
  for (const KeyPress& press : inputs.keys)
    for (const Shortcut& shortcut : shortcuts())
      if (shortcut.key == press.key && shortcut.modifiers == press.modifiers)
        shortcut.run(inputs, state, requests);
  // '?' is a character, not a key: where it sits depends on the keyboard layout.
  if (std::find(io.InputQueueCharacters.begin(), io.InputQueueCharacters.end(), ImWchar('?')) !=
      io.InputQueueCharacters.end())
    state.show_help = !state.show_help;
}

}  // namespace ballmouse::app
