// ballmouse-sculpt: sculpting with the ball and mouse. Parses the command line and hands over to
// the headless path or to the window.
#include <CLI/CLI.hpp>
#include <iostream>

#include "host/app/headless.h"
#include "host/app/run_sculptor.h"
#include "host/app/sculptor_options.h"

int main(int argc, char** argv) {
  CLI::App app{
      "ballmouse-sculpt: sculpt a mesh with a 6-DOF device in one hand and the mouse in "
      "the other"};
  ballmouse::app::SculptorOptions options;
  ballmouse::app::add_sculptor_options(app, options);
  CLI11_PARSE(app, argc, argv);

  if (!options.headless) return ballmouse::app::run_sculptor(options);
  if (!options.replay) {
    std::cerr << "ballmouse-sculpt: --headless needs --replay SESSION.jsonl\n";
    return 2;
  }
  ballmouse::sculpt::HeadlessOptions headless;
  headless.replay = *options.replay;
  headless.save = options.save;
  headless.ascii = options.ascii;
  return ballmouse::sculpt::run_headless(headless);
}
