#include "host/app/ui/ui_parts.h"

namespace ballmouse::app {

bool begin_panel(const char* title, ImVec2 position, float width, bool* open) {
  const ImVec2 display = ImGui::GetIO().DisplaySize;
  const ImVec2 at(position.x < 0.0f ? display.x + position.x - width : position.x,
                  position.y < 0.0f ? display.y + position.y : position.y);
  ImGui::SetNextWindowPos(at, ImGuiCond_FirstUseEver);
  ImGui::SetNextWindowSizeConstraints(ImVec2(width, 0.0f), ImVec2(width, display.y));
  return ImGui::Begin(title, open, ImGuiWindowFlags_AlwaysAutoResize);
}

}  // namespace ballmouse::app
