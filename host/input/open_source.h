// Picks the input source a user asked for (`--hid PATH | --serial PORT | --spacenav |
// --replay FILE`), or, when none is named, the first HID 6-DOF device and else spacenavd.
#pragma once

#include <memory>
#include <string>

#include "host/input/serial_source.h"
#include "host/input/source.h"

namespace ballmouse::input {

struct SourceChoice {
  std::string hid_path;
  std::string serial_port;
  bool spacenav = false;
  std::string replay_file;
  SerialOptions serial;
};

// Whether the user named a source; false means the automatic choice.
bool names_a_source(const SourceChoice& choice);

// Throws std::invalid_argument when more than one source is named, and RecordingError for a
// replay file that cannot be read or is malformed. Devices that are absent are no error: the
// source reports them and waits for them.
std::unique_ptr<Source> open_source(const SourceChoice& choice);

}  // namespace ballmouse::input
