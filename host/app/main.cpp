// ballmouse-sculpt: sculpting with the ball and mouse. Parses the command line and hands over to
// the headless path; the interactive sculptor (a window with the 6-DOF device and the mouse)
// will be the other path.
#include <CLI/CLI.hpp>
#include <iostream>

#include "host/app/headless.h"

int main(int argc, char** argv) {
  CLI::App app{
      "ballmouse-sculpt: sculpt a mesh with a 6-DOF device in one hand and the mouse in "
      "the other"};
  bool headless = false;
  ballmouse::sculpt::HeadlessOptions options;
  std::string replay;
  std::string save;
  app.add_flag("--headless", headless, "Run without a window: replay a session log");
  app.add_option("--replay", replay, "Session log to apply (JSON lines)");
  app.add_option("--save", save, "Write the mesh here afterwards (.obj, .off, .ply or .stl)");
  app.add_flag("--ascii", options.ascii, "Write PLY, STL or OFF as text instead of binary");
  CLI11_PARSE(app, argc, argv);

  if (!headless) {
    std::cerr << "ballmouse-sculpt: the interactive sculptor is not built yet; use "
                 "--headless --replay SESSION.jsonl [--save OUT]\n";
    return 2;
  }
  if (replay.empty()) {
    std::cerr << "ballmouse-sculpt: --headless needs --replay SESSION.jsonl\n";
    return 2;
  }
  options.replay = replay;
  if (!save.empty()) options.save = save;
  return ballmouse::sculpt::run_headless(options);
}
