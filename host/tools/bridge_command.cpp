// `ballmouse bridge get [--json] | set KEY VALUE | reset`, each with [--path PATH] before or after
// the verb: reads and writes the bridge's settings through its feature report 0x42
// (protocol/bridge_settings.h). `bootloader` and `flash` are bridge_flash_command.cpp's. A value is
// checked before any bridge is looked for. The bridge is the HID 6-DOF device whose serial number
// starts with "ballmouse" (docs/hid-devices.md §2.8);
// --path picks one when there are several.
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include "bridge_lookup.h"
#include "command_line.h"
#include "commands.h"
#include "host/common/json_text.h"
#include "host/input/hid_bridge.h"
#include "host/input/hid_bridge_settings_text.h"
#include "host/input/hid_enumeration.h"
#include "host/input/hid_hidapi_backend.h"

namespace ballmouse {

namespace {

struct BridgeOptions {
  std::string path;
  bool json = false;
  std::string key;
  std::string value;
};

enum class BridgeAction { get, set, reset };

void print_settings(const BridgeSettings& settings, bool json) {
  const auto items = input::format_bridge_settings(settings);
  if (json) {
    nlohmann::ordered_json out;
    for (const auto& [key, value] : items)
      out[key] = value;
    std::cout << to_json_line(out) << '\n';
    return;
  }
  for (const auto& [key, value] : items)
    std::cout << key << ' ' << value << '\n';
}

bool same_usb_id(const BridgeSettings& a, const BridgeSettings& b) {
  const UsbId first = bridge_usb_id(a);
  const UsbId second = bridge_usb_id(b);
  return first.vendor == second.vendor && first.product == second.product;
}

int run_bridge(BridgeAction action, const BridgeOptions& options) {
  if (action == BridgeAction::set) {
    BridgeSettings trial = default_bridge_settings();
    std::string error;
    if (!input::set_bridge_setting(trial, options.key, options.value, error)) {
      std::cerr << kBridgePrefix << error << '\n';
      return kExitUsage;
    }
  }
  const std::unique_ptr<input::HidBackend> backend = input::make_hidapi_backend();
  input::HidDeviceEntry entry;
  const std::unique_ptr<input::HidDevice> device = open_bridge(*backend, options.path, entry);
  if (!device) return kExitFailure;

  std::string error;
  BridgeSettings current = default_bridge_settings();
  if (action != BridgeAction::reset && !input::read_bridge_settings(*device, current, error)) {
    std::cerr << kBridgePrefix << entry.path << ": " << error << '\n';
    return kExitFailure;
  }
  if (action == BridgeAction::get) {
    print_settings(current, options.json);
    return 0;
  }

  BridgeSettings wanted = default_bridge_settings();
  if (action == BridgeAction::set) {
    wanted = current;
    if (!input::set_bridge_setting(wanted, options.key, options.value, error)) {
      std::cerr << kBridgePrefix << error << '\n';
      return kExitFailure;
    }
  }
  if (!input::write_bridge_settings(*device, wanted, error)) {
    std::cerr << kBridgePrefix << entry.path << ": " << error << '\n';
    return kExitFailure;
  }
  if (!same_usb_id(current, wanted) || action == BridgeAction::reset) {
    // A new USB identity shows once the bridge enumerates again; the old handle may be gone.
    const UsbId id = bridge_usb_id(wanted);
    std::cout << "written; the bridge's USB identity is "
              << input::vendor_product_text(id.vendor, id.product) << " once it enumerates again\n";
    print_settings(wanted, false);
    return 0;
  }
  BridgeSettings stored = current;
  if (!input::read_bridge_settings(*device, stored, error)) {
    std::cerr << kBridgePrefix << entry.path << ": written, but reading back failed: " << error
              << '\n';
    return 1;
  }
  if (input::format_bridge_settings(stored) != input::format_bridge_settings(wanted)) {
    std::cerr << kBridgePrefix << entry.path
              << ": the bridge kept other settings than those written\n";
    print_settings(stored, false);
    return 1;
  }
  print_settings(stored, false);
  return 0;
}

}  // namespace

void add_bridge_command(CLI::App& app, int& exit_code) {
  auto options = std::make_shared<BridgeOptions>();
  CLI::App* command = app.add_subcommand(
      "bridge", "Read or change the ballmouse bridge's settings over USB, or flash it");
  command->require_subcommand(1);
  command->add_option("--path", options->path, "The bridge's HID path, when there are several");

  CLI::App* get = command->add_subcommand("get", "Print the bridge's settings")->fallthrough();
  get->add_flag("--json", options->json, "One JSON object instead of KEY VALUE lines");
  get->callback([options, &exit_code] { exit_code = run_bridge(BridgeAction::get, *options); });

  std::string keys = "Settings:\n";
  for (const std::string_view key : input::bridge_setting_keys()) {
    keys += "  " + std::string(key) + ": " + input::bridge_setting_values(key) + "\n";
  }
  CLI::App* set = command->add_subcommand("set", "Change one setting")->fallthrough();
  set->add_option("key", options->key, "The setting's name (below)")->required();
  set->add_option("value", options->value, "Its new value")->required();
  set->footer(keys);
  set->callback([options, &exit_code] { exit_code = run_bridge(BridgeAction::set, *options); });

  CLI::App* reset = command->add_subcommand("reset", "Write the default settings")->fallthrough();
  reset->callback([options, &exit_code] { exit_code = run_bridge(BridgeAction::reset, *options); });

  add_bridge_flash_commands(*command, options->path, exit_code);
}

}  // namespace ballmouse
