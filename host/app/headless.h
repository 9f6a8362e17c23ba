// The headless path of ballmouse-sculpt: open a mesh, replay a session log onto it and optionally
// save the result.
// It never prompts and never reads or writes the interactive program's recovery files.
#pragma once

#include <filesystem>
#include <optional>

namespace ballmouse::sculpt {

struct HeadlessOptions {
  std::optional<std::filesystem::path> open;     // the mesh the replay starts from
  std::filesystem::path replay;                  // the session log
  std::optional<std::filesystem::path> save;     // where to write the mesh afterwards
  bool ascii = false;                            // text PLY/STL/OFF instead of binary
  std::optional<std::filesystem::path> timings;  // one JSON line per event (replay_timings.h)
};

/// @return the process exit status: 0 on success, 1 if the mesh, the log, the save or the
///         timing file failed (then nothing was written)
int run_headless(const HeadlessOptions& options);

}  // namespace ballmouse::sculpt
