// Each `ballmouse` subcommand registers itself on the application; its callback stores the
// process exit status in exit_code.
#pragma once

#include <CLI/CLI.hpp>

namespace ballmouse {

void add_decode_command(CLI::App& app, int& exit_code);
void add_emulate_command(CLI::App& app, int& exit_code);
void add_hid_decode_command(CLI::App& app, int& exit_code);
void add_devices_command(CLI::App& app, int& exit_code);
void add_bridge_command(CLI::App& app, int& exit_code);
void add_monitor_command(CLI::App& app, int& exit_code);
void add_record_command(CLI::App& app, int& exit_code);
void add_serve_command(CLI::App& app, int& exit_code);

}  // namespace ballmouse
