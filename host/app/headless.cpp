#include "host/app/headless.h"

#include <fstream>
#include <iostream>
#include <memory>

#include "host/app/replay_timings.h"

#include "host/sculpt/replay_session.h"
#include "host/sculpt/session.h"

namespace ballmouse::sculpt {

int run_headless(const HeadlessOptions& options) {
  // A timing file that cannot be written stops the run before any work is done.
  std::unique_ptr<ReplayTimingFile> timings;
  if (options.timings) {
    timings = std::make_unique<ReplayTimingFile>(*options.timings);
    if (!timings->error().empty()) {
      std::cerr << "ballmouse-sculpt: --timings: " << timings->error() << '\n';
      return 1;
    }
  }
  // Then the mesh: a file that cannot be opened stops the run before the replay.
  Session session(options.replay.parent_path());
  if (options.open) {
    const ApplyResult opened = session.apply(load_file_event(*options.open));
    for (const std::string& notice : opened.notices)
      std::cerr << "ballmouse-sculpt: " << notice << '\n';
    if (opened.kind != ApplyResult::Kind::done) {
      std::cerr << "ballmouse-sculpt: --open: " << load_file_failure(opened) << '\n';
      return 1;
    }
  }
  std::ifstream log(options.replay);
  if (!log) {
    std::cerr << "ballmouse-sculpt: cannot open session log '" << options.replay.string() << "'\n";
    return 1;
  }
  const ReplayResult replayed = replay_session(log, options.replay.string(), session, std::cerr,
                                               timings ? timings->observer() : nullptr);
  if (!replayed.ok) {
    std::cerr << "ballmouse-sculpt: " << replayed.error << '\n';
    return 1;
  }
  if (options.save) {
    SaveOptions save_options;
    save_options.binary = !options.ascii;
    // --save is relative to the working directory, like any command-line path.
    const ApplyResult saved = session.save(std::filesystem::absolute(*options.save), save_options);
    for (const std::string& notice : saved.notices)
      std::cerr << "ballmouse-sculpt: " << notice << '\n';
    if (saved.kind != ApplyResult::Kind::done) {
      std::cerr << "ballmouse-sculpt: " << saved.message << '\n';
      return 1;
    }
  }
  if (timings) {
    if (const std::string error = timings->commit(); !error.empty()) {
      std::cerr << "ballmouse-sculpt: --timings: " << error << '\n';
      return 1;
    }
  }
  std::cout << "replayed " << replayed.events << " events: " << session.mesh().n_vertices()
            << " vertices, " << session.mesh().n_faces() << " faces\n";
  return 0;
}

}  // namespace ballmouse::sculpt
