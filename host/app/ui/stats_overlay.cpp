// The frame-time and input-latency overlay, in the top-right corner of the 3D view.
#include "host/app/ui/ui_parts.h"

namespace ballmouse::app {

void draw_stats_overlay(const UiInputs& inputs, UiState& state) {
  const FrameStats& stats = inputs.stats;
  const ImVec2 display = ImGui::GetIO().DisplaySize;
  const float margin = 8.0f;
  ImGui::SetNextWindowPos(ImVec2(display.x / 2.0f, 28.0f + margin), ImGuiCond_Always,
                          ImVec2(0.5f, 0.0f));
  ImGui::SetNextWindowBgAlpha(0.6f);
  const ImGuiWindowFlags flags = ImGuiWindowFlags_NoDecoration | ImGuiWindowFlags_AlwaysAutoResize |
                                 ImGuiWindowFlags_NoSavedSettings |
                                 ImGuiWindowFlags_NoFocusOnAppearing | ImGuiWindowFlags_NoNav;
  if (ImGui::Begin("Frame stats", &state.show_stats, flags)) {
    const double fps = stats.frame_ms_average > 0.0 ? 1000.0 / stats.frame_ms_average : 0.0;
    ImGui::Text("frame %.2f ms (average %.2f ms, %.1f fps)", stats.frame_ms, stats.frame_ms_average,
                fps);
    ImGui::Text("6-DOF input to swap %.2f ms", stats.input_latency_ms);
    ImGui::Text("%zu triangles, %zu bytes uploaded", stats.triangles, stats.uploaded_bytes);
  }
  ImGui::End();
}

}  // namespace ballmouse::app
