// ballmouse-sculpt: sculpting with the ball and mouse. Parses the command line and hands over to
// the headless path or to the window.
#include <CLI/CLI.hpp>
#include <iostream>

#include "host/app/headless.h"
#include "host/app/run_sculptor.h"
#include "host/app/sculptor_options.h"
#include "host/sculpt/reuse_freed_memory.h"
#include "host/sculpt/session_commands.h"
#include "host/tools/command_line.h"

int main(int argc, char** argv) {
  ballmouse::sculpt::reuse_freed_memory();
  CLI::App app{
      "ballmouse-sculpt: sculpt a mesh with a 6-DOF device in one hand and the mouse in "
      "the other",
      "ballmouse-sculpt"};
  ballmouse::add_version_flag(app);
  ballmouse::app::SculptorOptions options;
  ballmouse::app::add_sculptor_options(app, options);
  if (const std::optional<int> stop = ballmouse::parse_command_line(app, argc, argv)) return *stop;

  if (options.list_session_commands) {
    if (options.listing_format == "markdown") {
      std::cout << ballmouse::sculpt::session_command_reference();
    } else {
      std::cout << ballmouse::sculpt::session_command_listing().dump(2) << '\n';
    }
    return 0;
  }
  if (!options.headless) return ballmouse::app::run_sculptor(options);
  ballmouse::sculpt::HeadlessOptions headless;
  headless.open = options.open;
  headless.replay = *options.replay;
  headless.save = options.save;
  headless.ascii = options.ascii;
  headless.timings = options.timings;
  return ballmouse::sculpt::run_headless(headless);
}
