#include "host/input/source_options.h"

namespace ballmouse::input {

std::vector<CLI::Option*> add_source_options(CLI::App& command, SourceChoice& choice,
                                             const std::string& recording_option) {
  CLI::Option* hid =
      command.add_option("--hid", choice.hid_path, "Read this HID device (/dev/hidrawN)");
  CLI::Option* serial = command.add_option(
      "--serial", choice.serial_port,
      "Read a Spaceball, Magellan or SpaceOrb on this serial port (/dev/ttyS0, /dev/ttyUSB0)");
  CLI::Option* spacenav =
      command.add_flag("--spacenav", choice.spacenav, "Read what spacenavd delivers");
  CLI::Option* recording = command.add_option(recording_option, choice.replay_file,
                                              "Play back a file written by `ballmouse record`");
  recording->check(CLI::ExistingFile);
  command
      .add_flag("--compressed", choice.serial.compressed,
                "Ask a Magellan on --serial for the compressed data format")
      ->needs(serial);
  hid->excludes(serial)->excludes(spacenav)->excludes(recording);
  serial->excludes(spacenav)->excludes(recording);
  spacenav->excludes(recording);
  return {hid, serial, spacenav, recording};
}

}  // namespace ballmouse::input
