#include "firmware/usb/usb_descriptors.h"

#include <avr/pgmspace.h>

#include "firmware/usb/dcd.h"
#include "firmware/usb/hid_device.h"
#include "firmware/usb/usb_types.h"
#include "firmware/usb/usbd.h"
#include "protocol/personality_profile.h"

namespace ballmouse {
namespace {

// bcdDevice 0.1.0, the project's version.
constexpr uint16_t kDeviceVersion = 0x0010;
constexpr uint16_t kUsbVersion = 0x0200;
constexpr uint16_t kHidVersion = 0x0111;
constexpr uint8_t kHidClass = 0x03;
constexpr uint8_t kInterruptTransfer = 0x03;
constexpr uint8_t kBusPowered = 0x80;   // bit 7 must be set (USB 2.0 9.6.3); no remote wake-up
constexpr uint8_t kMaxPower = 100 / 2;  // 100 mA, in 2 mA units
constexpr uint16_t kEnglishUs = 0x0409;

// The configuration descriptor set, as GET_DESCRIPTOR(configuration) returns it.
struct __attribute__((packed)) BridgeConfiguration {
  ConfigurationDescriptor configuration;
  InterfaceDescriptor hid_interface;
  HidDescriptor hid;
  EndpointDescriptor hid_in;
};
static_assert(sizeof(BridgeConfiguration) == 9 + 9 + 9 + 7, "one interface, HID, one endpoint");
static_assert(sizeof(BridgeConfiguration) <= kControlBufferSize, "built in the control buffer");

const char kSerialPrefix[] PROGMEM = "ballmouse-";

struct Identity {
  PersonalityProfile profile;
  PersonalityIdentity usb;
  uint8_t chip_id[kChipIdLength];
};

Identity identity;

HidDescriptor hid_descriptor() {
  return HidDescriptor{sizeof(HidDescriptor),
                       kHidDescriptorType,
                       kHidVersion,
                       0,
                       1,
                       kReportDescriptorType,
                       identity.profile.report_descriptor_length};
}

DeviceDescriptor device_descriptor() {
  return DeviceDescriptor{sizeof(DeviceDescriptor),
                          kDeviceDescriptorType,
                          kUsbVersion,
                          0,  // class, subclass and protocol per interface (docs/bridge.md §3)
                          0,
                          0,
                          kEp0Size,
                          identity.usb.usb_id.vendor,
                          identity.usb.usb_id.product,
                          kDeviceVersion,
                          kManufacturerStringIndex,
                          kProductStringIndex,
                          kSerialStringIndex,
                          1};
}

BridgeConfiguration configuration_descriptor() {
  return BridgeConfiguration{
      {sizeof(ConfigurationDescriptor), kConfigurationDescriptorType, sizeof(BridgeConfiguration),
       kInterfaceCount, kConfigurationValue, 0, kBusPowered, kMaxPower},
      {sizeof(InterfaceDescriptor), kInterfaceDescriptorType, kHidInterfaceNumber, 0, 1, kHidClass,
       0, 0, 0},  // subclass 0 and protocol 0: no boot interface
      hid_descriptor(),
      {sizeof(EndpointDescriptor), kEndpointDescriptorType, kHidInEndpoint, kInterruptTransfer,
       kHidInEndpointSize, kHidPollIntervalMs}};
}

template <typename Descriptor>
bool reply_with(const Descriptor& descriptor, ControlReply* reply) {
  uint8_t* buffer = usbd_control_buffer();
  const uint8_t* bytes = reinterpret_cast<const uint8_t*>(&descriptor);
  for (uint8_t i = 0; i < sizeof(Descriptor); ++i)
    buffer[i] = bytes[i];
  *reply = ControlReply{buffer, sizeof(Descriptor), Memory::ram};
  return true;
}

char hex_digit(uint8_t nibble) {
  return static_cast<char>(nibble < 10 ? '0' + nibble : 'A' + nibble - 10);
}

// USB 2.0 9.6.7: the length, the type, then UTF-16LE code units; every text here is ASCII.
class StringBuilder {
 public:
  StringBuilder() : buffer_(usbd_control_buffer()), length_(2) {}

  void append(char character) {
    if (length_ + 2 > kControlBufferSize) return;
    buffer_[length_++] = static_cast<uint8_t>(character);
    buffer_[length_++] = 0;
  }
  void append_flash(const char* text) {
    for (char character = pgm_read_byte(text); character != 0; character = pgm_read_byte(++text)) {
      append(character);
    }
  }
  bool reply(ControlReply* reply) {
    buffer_[0] = length_;
    buffer_[1] = kStringDescriptorType;
    *reply = ControlReply{buffer_, length_, Memory::ram};
    return true;
  }

 private:
  uint8_t* buffer_;
  uint8_t length_;
};

bool string_descriptor(uint8_t index, ControlReply* reply) {
  StringBuilder text;
  switch (index) {
    case kLanguageStringIndex: {
      uint8_t* buffer = usbd_control_buffer();
      buffer[0] = 4;
      buffer[1] = kStringDescriptorType;
      buffer[2] = kEnglishUs & 0xFF;
      buffer[3] = kEnglishUs >> 8;
      *reply = ControlReply{buffer, 4, Memory::ram};
      return true;
    }
    case kManufacturerStringIndex:
      text.append_flash(identity.profile.manufacturer);
      return text.reply(reply);
    case kProductStringIndex:
      text.append_flash(identity.usb.product);
      return text.reply(reply);
    case kSerialStringIndex:
      text.append_flash(kSerialPrefix);
      for (uint8_t byte : identity.chip_id) {
        text.append(hex_digit(static_cast<uint8_t>(byte >> 4)));
        text.append(hex_digit(static_cast<uint8_t>(byte & 0x0F)));
      }
      return text.reply(reply);
    default:
      return false;
  }
}

}  // namespace

const UsbInterface kUsbInterfaces[kInterfaceCount] = {
    {&kHidClassDriver, {kHidInEndpoint, kHidInEndpointSize}},
};
const uint8_t kUsbInterfaceCount = kInterfaceCount;

void usb_descriptors_set_identity(const BridgeSettings& settings) {
  identity.profile = personality_profile(settings.personality);
  identity.usb = personality_identity(identity.profile, settings.pro_usb_id);
}

const PersonalityProfile& usb_descriptors_profile() {
  return identity.profile;
}

UsbId usb_descriptors_usb_id() {
  return identity.usb.usb_id;
}

void usb_descriptors_set_chip_id(const uint8_t id[kChipIdLength]) {
  for (uint8_t i = 0; i < kChipIdLength; ++i)
    identity.chip_id[i] = id[i];
}

bool usbd_descriptor_cb(uint8_t type, uint8_t index, ControlReply* reply) {
  switch (type) {
    case kDeviceDescriptorType:
      return reply_with(device_descriptor(), reply);
    case kConfigurationDescriptorType:
      USB_VERIFY(index == 0);
      return reply_with(configuration_descriptor(), reply);
    case kStringDescriptorType:
      return string_descriptor(index, reply);
    case kHidDescriptorType:
      return reply_with(hid_descriptor(), reply);
    case kReportDescriptorType: {
      *reply = ControlReply{identity.profile.report_descriptor,
                            identity.profile.report_descriptor_length, Memory::flash};
      return true;
    }
    default:
      return false;
  }
}

}  // namespace ballmouse
