#include "bridge_lookup.h"

#include <iostream>
#include <vector>

#include "host/input/hid_bridge.h"
#include "host/input/hid_enumeration.h"

namespace ballmouse {

std::unique_ptr<input::HidDevice> open_bridge(input::HidBackend& backend, const std::string& path,
                                              input::HidDeviceEntry& chosen) {
  const std::vector<input::HidDeviceEntry> all = backend.enumerate();
  const std::vector<input::HidDeviceEntry> devices = input::select_6dof_devices(all);
  std::vector<input::HidDeviceEntry> bridges = input::find_bridges(devices);
  if (!path.empty()) {
    std::erase_if(bridges, [&path](const auto& entry) { return entry.path != path; });
  }
  if (bridges.empty()) {
    std::cerr << kBridgePrefix << "no ballmouse bridge found" << (path.empty() ? "" : " at " + path)
              << " (a bridge's USB serial number starts with \"ballmouse\"; `ballmouse devices` "
                 "lists what is there)\n";
    return nullptr;
  }
  if (bridges.size() > 1) {
    std::cerr << kBridgePrefix << "several bridges; choose one with --path:\n";
    for (const input::HidDeviceEntry& entry : bridges) {
      std::cerr << "  " << entry.path << "  serial " << entry.serial_number << '\n';
    }
    return nullptr;
  }
  chosen = bridges.front();
  input::HidOpenResult opened = backend.open(chosen.path);
  if (!opened.device) std::cerr << kBridgePrefix << chosen.path << ": " << opened.message << '\n';
  return std::move(opened.device);
}

}  // namespace ballmouse
