// Each `ballmouse` subcommand registers itself on the application; its callback stores the
// process exit status in exit_code.
#pragma once

#include <CLI/CLI.hpp>
#include <string>

namespace ballmouse {

void add_decode_command(CLI::App& app, int& exit_code);
void add_emulate_command(CLI::App& app, int& exit_code);
void add_hid_decode_command(CLI::App& app, int& exit_code);
void add_devices_command(CLI::App& app, int& exit_code);
void add_bridge_command(CLI::App& app, int& exit_code);
// `bridge bootloader` and `bridge flash`, under the `bridge` command whose --path is bridge_path.
void add_bridge_flash_commands(CLI::App& bridge, const std::string& bridge_path, int& exit_code);
void add_monitor_command(CLI::App& app, int& exit_code);
void add_record_command(CLI::App& app, int& exit_code);
void add_serve_command(CLI::App& app, int& exit_code);

}  // namespace ballmouse
