// The headless path of ballmouse-sculpt: replay a session log and optionally save the mesh.
// It never prompts and never reads or writes the interactive program's recovery files.
#pragma once

#include <filesystem>
#include <optional>

namespace ballmouse::sculpt {

struct HeadlessOptions {
  std::filesystem::path replay;               // the session log
  std::optional<std::filesystem::path> save;  // where to write the mesh afterwards
  bool ascii = false;                         // text PLY/STL/OFF instead of binary
};

/// @return the process exit status: 0 on success, 1 if the log or the save failed
int run_headless(const HeadlessOptions& options);

}  // namespace ballmouse::sculpt
