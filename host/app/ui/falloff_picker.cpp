// The decay function f(r) of a deformation: a combo of every falloff and a plot of the chosen
// one on r in [0, 1] (docs/sculpting.md §3.4).
#include <array>

#include "host/app/ui/ui_parts.h"
#include "host/sculpt/falloff.h"

namespace ballmouse::app {
namespace {

constexpr int kPlotSamples = 101;

std::array<float, kPlotSamples> sample_falloff(sculpt::Falloff falloff) {
  std::array<float, kPlotSamples> samples{};
  for (int i = 0; i < kPlotSamples; ++i)
    samples[static_cast<size_t>(i)] =
        static_cast<float>(sculpt::falloff_weight(falloff, i / double(kPlotSamples - 1)));
  return samples;
}

}  // namespace

void draw_falloff_picker(const UiInputs& inputs, UiRequests& requests) {
  const sculpt::Falloff current = inputs.session.falloff();
  const std::string current_name(sculpt::falloff_name(current));
  if (ImGui::BeginCombo("f(r) (F)", current_name.c_str(), ImGuiComboFlags_HeightLargest)) {
    for (const sculpt::Falloff falloff : sculpt::kFalloffs) {
      const std::string name(sculpt::falloff_name(falloff));
      if (ImGui::Selectable(name.c_str(), falloff == current) && falloff != current)
        send_command(requests, "falloff", {{"falloff", name}});
    }
    ImGui::EndCombo();
  }
  const std::array<float, kPlotSamples> samples = sample_falloff(current);
  // ImGui 1.86's PlotLines takes no negative size: the panel's width comes through the item width.
  ImGui::SetNextItemWidth(-1.0f);
  ImGui::PlotLines("##falloff plot", samples.data(), kPlotSamples, 0, "f(r), r from 0 to 1", 0.0f,
                   1.0f, ImVec2(0.0f, 80.0f));
}

}  // namespace ballmouse::app
