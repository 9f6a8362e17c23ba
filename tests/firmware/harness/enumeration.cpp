#include "enumeration.h"

namespace ballmouse::sim {

namespace {

constexpr std::uint8_t kAddressEnable = 0x80;  // UDADDR.ADDEN

class Enumerator {
 public:
  Enumerator(Board& board, UsbHost& host) : board_(board), host_(host) {}

  EnumeratedDevice run(Cycles attach_within);

 private:
  // A control read whose failure is a problem; returns the data stage, empty on failure.
  std::vector<std::uint8_t> read(const SetupPacket& setup, const std::string& what) {
    const ControlResult result = host_.control_read(setup);
    if (!result.ok()) fail(what + ": " + outcome_name(result.outcome));
    return result.data;
  }
  bool write(const SetupPacket& setup, const std::string& what) {
    const ControlResult result = host_.control_write(setup);
    if (!result.ok()) fail(what + ": " + outcome_name(result.outcome));
    return result.ok();
  }
  void fail(const std::string& problem) { device_.problems.push_back(problem); }

  void reset_bus() {
    host_.bus_reset();
    board_.run_for(kResetRecovery);
  }
  bool address_device();
  void read_device_descriptor();
  void read_configuration();
  std::string read_string(std::uint8_t index, const std::string& what);
  void configure();
  void start_hid();

  Board& board_;
  UsbHost& host_;
  EnumeratedDevice device_;
};

EnumeratedDevice Enumerator::run(Cycles attach_within) {
  if (!board_.run_until([this] { return host_.attached(); }, board_.now() + attach_within)) {
    fail("the device did not attach within " +
         std::to_string(attach_within / kCyclesPerMillisecond) + " ms");
    return device_;
  }
  board_.run_until(host_.attached_at() + kConnectDebounce);

  // Linux reads the first packet of the device descriptor before it gives an address, to learn
  // bMaxPacketSize0, then resets again.
  reset_bus();
  const std::vector<std::uint8_t> first =
      read(get_descriptor(kDeviceDescriptor, 0, 64), "GET_DESCRIPTOR(device, 64) at address 0");
  if (first.size() < 8) {
    fail("the first device descriptor read gave " + std::to_string(first.size()) +
         " bytes; a host needs 8");
    return device_;
  }
  reset_bus();
  host_.set_ep0_size(first[7]);
  if (!address_device()) return device_;
  read_device_descriptor();
  if (!device_.device) return device_;
  read_configuration();
  if (!device_.configuration) return device_;

  const std::vector<std::uint8_t> languages =
      read(get_descriptor(kStringDescriptor, 0, 255), "GET_DESCRIPTOR(string 0)");
  if (auto ids = parse_language_ids(languages, device_.problems)) device_.languages = *ids;
  device_.product = read_string(device_.device->product_index, "product");
  device_.manufacturer = read_string(device_.device->manufacturer_index, "manufacturer");
  device_.serial_number = read_string(device_.device->serial_index, "serial number");

  const std::vector<std::uint8_t> status = read(get_status(), "GET_STATUS(device)");
  if (status.size() == 2) {
    device_.device_status = static_cast<std::uint16_t>(status[0] | status[1] << 8);
  } else if (!status.empty()) {
    fail("GET_STATUS(device) gave " + std::to_string(status.size()) + " bytes, not 2");
  }
  configure();
  start_hid();
  return device_;
}

// USB 2.0 9.4.6; docs/testing.md §5.4.3: the address takes effect only after the status
// stage, so UDADDR.ADDEN must not be set before the host has read the status packet.
bool Enumerator::address_device() {
  if (!write(set_address(kDeviceAddress), "SET_ADDRESS")) return false;
  const Cycles status_done = host_.last_status_stage_at();
  board_.run_for(kSetAddressRecovery);
  if (host_.device_address() != (kAddressEnable | kDeviceAddress)) {
    fail("after SET_ADDRESS(7) UDADDR reads " + std::to_string(host_.device_address()) +
         ", expected 0x87");
    return false;
  }
  if (host_.address_enabled_at() < status_done) {
    fail("ADDEN was set before the SET_ADDRESS status stage completed");
  }
  return true;
}

void Enumerator::read_device_descriptor() {
  device_.device_bytes =
      read(get_descriptor(kDeviceDescriptor, 0, 18), "GET_DESCRIPTOR(device, 18)");
  device_.device = parse_device_descriptor(device_.device_bytes, device_.problems);
  if (!device_.device) return;
  const DeviceDescriptor& descriptor = *device_.device;
  const std::uint8_t size = descriptor.max_packet_size0;
  if (size != 8 && size != 16 && size != 32 && size != 64) {
    fail("bMaxPacketSize0 " + std::to_string(size) + " is not 8, 16, 32 or 64 (USB 2.0 9.6.1)");
  }
  host_.set_ep0_size(size);
  if (descriptor.configuration_count == 0) fail("bNumConfigurations is 0");
}

void Enumerator::read_configuration() {
  const std::vector<std::uint8_t> head =
      read(get_descriptor(kConfigurationDescriptor, 0, 9), "GET_DESCRIPTOR(configuration, 9)");
  if (head.size() != 9) {
    fail("GET_DESCRIPTOR(configuration, 9) gave " + std::to_string(head.size()) + " bytes");
    return;
  }
  const std::uint16_t total = static_cast<std::uint16_t>(head[2] | head[3] << 8);
  // Linux asks for the whole configuration with wTotalLength, after the 9-byte header.
  device_.configuration_bytes =
      read(get_descriptor(kConfigurationDescriptor, 0, total), "GET_DESCRIPTOR(configuration)");
  device_.configuration =
      parse_configuration_descriptor(device_.configuration_bytes, device_.problems);
  if (!device_.configuration) return;
  if (!(device_.configuration->attributes & 0x80)) fail("bmAttributes bit 7 is not set");
  for (const InterfaceDescriptor& interface : device_.configuration->interfaces) {
    for (const EndpointDescriptor& endpoint : interface.endpoints) {
      // docs/testing.md §5.6.4, §5.6.6: endpoints 1-4, at most 64 bytes.
      const int number = endpoint.address & 0x0F;
      if (number == 0 || number > 4) {
        fail("endpoint " + std::to_string(number) + " is outside 1-4 (docs/testing.md §5.6.4)");
      }
      if (endpoint.max_packet_size == 0 || endpoint.max_packet_size > 64) {
        fail("endpoint " + std::to_string(number) + " has wMaxPacketSize " +
             std::to_string(endpoint.max_packet_size));
      }
      if ((endpoint.attributes & 0x03) == 0x03 && endpoint.interval == 0) {
        fail("interrupt endpoint " + std::to_string(number) + " has bInterval 0");
      }
      if ((endpoint.address & 0x80) && (endpoint.attributes & 0x03) == 0x03 &&
          device_.in_endpoint == 0) {
        device_.in_endpoint = endpoint.address;
      }
    }
  }
}

std::string Enumerator::read_string(std::uint8_t index, const std::string& what) {
  if (index == 0) return {};
  const std::uint16_t language = device_.languages.empty() ? kEnglishUs : device_.languages[0];
  const std::vector<std::uint8_t> bytes =
      read(get_descriptor(kStringDescriptor, index, 255, language),
           "GET_DESCRIPTOR(" + what + " string)");
  if (bytes.empty()) return {};
  return parse_string_descriptor(bytes, device_.problems).value_or("");
}

void Enumerator::configure() {
  const std::uint8_t value = device_.configuration->value;
  if (!write(set_configuration(value), "SET_CONFIGURATION(" + std::to_string(value) + ")")) return;
  const std::vector<std::uint8_t> current = read(get_configuration(), "GET_CONFIGURATION");
  if (current.size() != 1) {
    fail("GET_CONFIGURATION gave " + std::to_string(current.size()) + " bytes, not 1");
    return;
  }
  device_.configuration_value = current[0];
  if (current[0] != value) {
    fail("GET_CONFIGURATION reads " + std::to_string(current[0]) + " after SET_CONFIGURATION(" +
         std::to_string(value) + ")");
  }
}

// usbhid: SET_IDLE(0) on the interface, then the report descriptor of the length the HID
// descriptor declares, then interrupt IN polling.
void Enumerator::start_hid() {
  for (const InterfaceDescriptor& interface : device_.configuration->interfaces) {
    if (interface.interface_class != 3) continue;
    if (!interface.hid) {
      fail("HID interface " + std::to_string(interface.number) + " has no HID descriptor");
      return;
    }
    write(set_idle(0, 0, interface.number), "SET_IDLE(0)");
    const std::uint16_t length = interface.hid->report_descriptor_length;
    device_.report_descriptor =
        read(get_report_descriptor(interface.number, length), "GET_DESCRIPTOR(report)");
    if (device_.report_descriptor.size() != length) {
      fail("the report descriptor came with " + std::to_string(device_.report_descriptor.size()) +
           " bytes; the HID descriptor declares " + std::to_string(length));
    }
    if (device_.in_endpoint == 0) {
      fail("the HID interface has no interrupt IN endpoint");
      return;
    }
    host_.start_polling(device_.in_endpoint);
    return;
  }
  fail("no HID interface (class 3)");
}

}  // namespace

EnumeratedDevice enumerate_like_linux(Board& board, UsbHost& host, Cycles attach_within) {
  return Enumerator(board, host).run(attach_within);
}

}  // namespace ballmouse::sim
