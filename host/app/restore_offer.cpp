#include "host/app/restore_offer.h"

#include <imgui.h>

namespace ballmouse::app {

RestoreChoice draw_restore_offer(const std::filesystem::path& folder) {
  constexpr const char* kTitle = "Restore your work?";
  if (!ImGui::IsPopupOpen(kTitle)) ImGui::OpenPopup(kTitle);
  RestoreChoice choice = RestoreChoice::undecided;
  const ImVec2 centre = ImGui::GetMainViewport()->GetCenter();
  ImGui::SetNextWindowPos(centre, ImGuiCond_Always, ImVec2(0.5f, 0.5f));
  if (ImGui::BeginPopupModal(kTitle, nullptr, ImGuiWindowFlags_AlwaysAutoResize)) {
    ImGui::TextUnformatted("The last session did not end cleanly.");
    ImGui::Text("Its work is kept in %s.", folder.string().c_str());
    if (ImGui::Button("Restore")) choice = RestoreChoice::restore;
    ImGui::SameLine();
    if (ImGui::Button("Discard")) choice = RestoreChoice::discard;
    if (choice != RestoreChoice::undecided) ImGui::CloseCurrentPopup();
    ImGui::EndPopup();
  }
  return choice;
}

}  // namespace ballmouse::app
