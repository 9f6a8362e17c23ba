// The offer, after a session that did not end cleanly, to bring its work back.
#pragma once

#include <filesystem>

namespace ballmouse::app {

enum class RestoreChoice { undecided, restore, discard };

/// Draws the modal dialog (between ImGui::NewFrame and ImGui::Render).
///
/// @param folder  where the recovery file is, to tell the user
/// @return what the user chose this frame
RestoreChoice draw_restore_offer(const std::filesystem::path& folder);

}  // namespace ballmouse::app
