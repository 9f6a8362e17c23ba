#include "device.h"

namespace ballmouse::emulator {

std::unique_ptr<Device> make_device(std::string_view short_name) {
  if (auto device = make_spaceball_device(short_name)) return device;
  if (auto device = make_magellan_device(short_name)) return device;
  return make_spaceorb_device(short_name);
}

}  // namespace ballmouse::emulator
