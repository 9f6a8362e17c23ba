// `ballmouse serve`: a serial ball as the bridge's HID device through /dev/uhid, with no
// hardware. One thread, one poll(2) loop over the serial port (host/input/serial_worker.h) and
// /dev/uhid: a byte in is decoded, mapped and paced (virtual_bridge.h) and its report written
// before the loop sleeps again. The kernel's requests are answered as the bridge answers them;
// settings written through feature report 0x42 are saved to the settings file before they take
// effect, and a change of USB identity creates the device again (as the bridge re-enumerates).
#pragma once

#include <filesystem>
#include <functional>
#include <optional>
#include <string>

#include "host/serve/uhid_device.h"
#include "protocol/hid_reports.h"

namespace ballmouse::serve {

struct ServeOptions {
  std::string port;
  std::optional<Personality> personality;  // replaces the file's, and is saved there
  std::filesystem::path settings_path;
  std::string uhid_path = "/dev/uhid";
};

// Serves until `stop` returns true (checked at least once a second and after every signal).
// Messages go to stderr as "ballmouse serve: ..."; returns the exit status.
int serve(const ServeOptions& options, const std::function<bool()>& stop);
// The same on a uhid device already open instead of options.uhid_path: the latency benchmark
// passes one end of a socketpair.
int serve(const ServeOptions& options, std::optional<UhidDevice> uhid,
          const std::function<bool()>& stop);

}  // namespace ballmouse::serve
