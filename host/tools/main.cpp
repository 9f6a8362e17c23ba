// `ballmouse`: the command-line tool. One file per subcommand (see commands.h).
#include <iostream>

#include <CLI/CLI.hpp>

#include "commands.h"

int main(int argc, char** argv) {
  CLI::App app{"ballmouse: serial 6-DOF controllers (Spaceball, Magellan, SpaceOrb) on modern PCs"};
  app.require_subcommand(1);
  int exit_code = 0;
  ballmouse::add_decode_command(app, exit_code);
  ballmouse::add_emulate_command(app, exit_code);
  ballmouse::add_hid_decode_command(app, exit_code);
  ballmouse::add_devices_command(app, exit_code);
  ballmouse::add_bridge_command(app, exit_code);
  ballmouse::add_monitor_command(app, exit_code);
  ballmouse::add_record_command(app, exit_code);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& error) {
    return app.exit(error);
  } catch (const std::exception& error) {
    std::cerr << "ballmouse: " << error.what() << '\n';
    return 1;
  }
  return exit_code;
}
