// `ballmouse`: the command-line tool. One file per subcommand (see commands.h); the exit status
// follows host/tools/command_line.h.
#include <iostream>

#include <CLI/CLI.hpp>

#include "command_line.h"
#include "commands.h"

int main(int argc, char** argv) {
  CLI::App app{"ballmouse: serial 6-DOF controllers (Spaceball, Magellan, SpaceOrb) on modern PCs",
               "ballmouse"};
  app.require_subcommand(1);
  ballmouse::add_version_flag(app);
  int exit_code = ballmouse::kExitSuccess;
  ballmouse::add_decode_command(app, exit_code);
  ballmouse::add_emulate_command(app, exit_code);
  ballmouse::add_hid_decode_command(app, exit_code);
  ballmouse::add_devices_command(app, exit_code);
  ballmouse::add_bridge_command(app, exit_code);
  ballmouse::add_monitor_command(app, exit_code);
  ballmouse::add_record_command(app, exit_code);
  ballmouse::add_serve_command(app, exit_code);
  try {
    if (const std::optional<int> stop = ballmouse::parse_command_line(app, argc, argv)) {
      return *stop;
    }
  } catch (const std::exception& error) {
    std::cerr << "ballmouse: " << error.what() << '\n';
    return ballmouse::kExitFailure;
  }
  return exit_code;
}
