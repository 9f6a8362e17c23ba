#include "firmware/usb/usbd.h"

#include "firmware/usb/usb_descriptors.h"

namespace ballmouse {
namespace {

// USB 2.0 9.2.6.4 allows 5 s for a whole control transfer and 500 ms per data packet; a
// transfer that stops moving for that long is given up, so that the main loop may sleep again.
constexpr uint32_t kControlStallTimeoutMs = 500;

enum class DeviceState : uint8_t { detached, powered, default_state, addressed, configured };

enum class Stage : uint8_t {
  idle,
  data_in,         // sending the data stage
  data_in_zlp,     // the data stage ended on a full packet short of wLength: a zero-length one
  status_out,      // waiting for the host's zero-length OUT
  data_out,        // receiving the data stage
  status_in,       // the zero-length IN is due
  status_in_sent,  // waiting for the host to take it
};

struct ControlTransfer {
  Stage stage;
  SetupPacket setup;
  const uint8_t* data;
  uint16_t remaining;
  Memory memory;
  bool short_reply;  // the reply is shorter than wLength
  uint16_t received;
  const UsbClassDriver* receiver;  // gets the data stage of a host-to-device request
  uint32_t last_progress_ms;
};

struct UsbDevice {
  DeviceState state;
  bool suspended;
  bool address_pending;  // SET_ADDRESS waits for its status stage
  uint8_t address;
  uint8_t configuration;
  uint8_t open_in_endpoints;    // bit n: IN endpoint n is open
  uint8_t halted_in_endpoints;  // bit n: IN endpoint n is halted (SET_FEATURE(ENDPOINT_HALT))
  uint16_t assert_failures;
  ControlTransfer control;
  uint8_t buffer[kControlBufferSize];
};

UsbDevice device;

uint8_t endpoint_number(uint8_t address) {
  return address & 0x0F;
}

bool configured() {
  return device.state == DeviceState::configured;
}

bool addressed_or_configured() {
  return device.state == DeviceState::addressed || device.state == DeviceState::configured;
}

void reset_drivers() {
  for (uint8_t i = 0; i < kUsbInterfaceCount; ++i)
    kUsbInterfaces[i].driver->reset();
  device.open_in_endpoints = 0;
  device.halted_in_endpoints = 0;
}

void abandon_control() {
  device.control.stage = Stage::idle;
  device.address_pending = false;
}

void on_bus_reset() {
  reset_drivers();
  abandon_control();
  device.state = DeviceState::default_state;
  device.suspended = false;
  device.address = 0;
  device.configuration = 0;
}

ControlReply reply_from_buffer(uint8_t length) {
  return ControlReply{device.buffer, length, Memory::ram};
}

// Replies of one or two bytes, built in the control buffer.
bool reply_bytes(ControlReply* reply, uint8_t first, uint8_t second, uint8_t length) {
  device.buffer[0] = first;
  device.buffer[1] = second;
  *reply = reply_from_buffer(length);
  return true;
}

bool set_configuration(uint8_t value) {
  USB_VERIFY(value == 0 || value == kConfigurationValue);
  reset_drivers();
  device.configuration = 0;
  device.state = DeviceState::addressed;
  if (value == 0) return true;
  for (uint8_t i = 0; i < kUsbInterfaceCount; ++i)
    USB_ASSERT(kUsbInterfaces[i].driver->open(kUsbInterfaces[i].in_endpoint));
  device.configuration = value;
  device.state = DeviceState::configured;
  return true;
}

bool device_request(const SetupPacket& setup, ControlReply* reply) {
  switch (setup.request) {
    case kGetStatus:
      // Bus-powered, no remote wake-up (USB 2.0 9.4.5).
      USB_VERIFY(is_device_to_host(setup) && setup.value == 0 && setup.index == 0);
      return reply_bytes(reply, 0, 0, 2);
    case kSetAddress:
      USB_VERIFY(!is_device_to_host(setup) && setup.value <= 127 && setup.index == 0 &&
                 setup.length == 0 && device.state != DeviceState::configured);
      device.address = static_cast<uint8_t>(setup.value);
      dcd_set_address(device.address);
      device.address_pending = true;
      return true;
    case kGetDescriptor:
      USB_VERIFY(is_device_to_host(setup));
      USB_VERIFY(value_high(setup) == kDeviceDescriptorType ||
                 value_high(setup) == kConfigurationDescriptorType ||
                 value_high(setup) == kStringDescriptorType);
      return usbd_descriptor_cb(value_high(setup), value_low(setup), reply);
    case kGetConfiguration:
      USB_VERIFY(is_device_to_host(setup) && addressed_or_configured());
      return reply_bytes(reply, device.configuration, 0, 1);
    case kSetConfiguration:
      USB_VERIFY(!is_device_to_host(setup) && setup.length == 0 && addressed_or_configured());
      return set_configuration(value_low(setup));
    default:
      // CLEAR/SET_FEATURE: no remote wake-up and no test modes at full speed; SET_DESCRIPTOR.
      return false;
  }
}

bool interface_request(const SetupPacket& setup, ControlReply* reply) {
  USB_VERIFY(configured());
  const uint8_t interface = static_cast<uint8_t>(setup.index & 0xFF);
  USB_VERIFY(interface < kUsbInterfaceCount);
  if (request_kind(setup) == RequestKind::standard) {
    switch (setup.request) {
      case kGetStatus:
        USB_VERIFY(is_device_to_host(setup));
        return reply_bytes(reply, 0, 0, 2);
      case kGetInterface:
        USB_VERIFY(is_device_to_host(setup));
        return reply_bytes(reply, 0, 0, 1);  // alternate setting 0, the only one
      case kSetInterface:
        USB_VERIFY(!is_device_to_host(setup) && setup.value == 0);
        return true;
      case kGetDescriptor:
        break;  // the class descriptors belong to the class
      default:
        return false;
    }
  }
  const UsbClassDriver* driver = kUsbInterfaces[interface].driver;
  if (!driver->control_request(setup, reply)) return false;
  device.control.receiver = driver;
  return true;
}

bool endpoint_request(const SetupPacket& setup, ControlReply* reply) {
  USB_VERIFY(request_kind(setup) == RequestKind::standard);
  const uint8_t address = static_cast<uint8_t>(setup.index & 0xFF);
  const uint8_t number = endpoint_number(address);
  const bool control = number == 0;
  USB_VERIFY(control || (configured() && (address & kDirectionIn) != 0 &&
                         (device.open_in_endpoints >> number & 1) != 0));
  const uint8_t bit = static_cast<uint8_t>(1 << number);
  switch (setup.request) {
    case kGetStatus:
      USB_VERIFY(is_device_to_host(setup));
      return reply_bytes(reply, (device.halted_in_endpoints & bit) != 0 ? 1 : 0, 0, 2);
    case kClearFeature:
      USB_VERIFY(setup.value == kEndpointHaltFeature);
      if (control) return true;
      dcd_edpt_clear_stall(number);
      device.halted_in_endpoints = static_cast<uint8_t>(device.halted_in_endpoints & ~bit);
      return true;
    case kSetFeature:
      USB_VERIFY(setup.value == kEndpointHaltFeature);
      if (control) return true;
      dcd_edpt_stall(number);
      device.halted_in_endpoints = static_cast<uint8_t>(device.halted_in_endpoints | bit);
      return true;
    default:
      return false;
  }
}

bool dispatch(const SetupPacket& setup, ControlReply* reply) {
  switch (recipient(setup)) {
    case Recipient::device:
      return request_kind(setup) == RequestKind::standard && device_request(setup, reply);
    case Recipient::interface:
      return (request_kind(setup) == RequestKind::standard ||
              request_kind(setup) == RequestKind::class_specific) &&
             interface_request(setup, reply);
    case Recipient::endpoint:
      return endpoint_request(setup, reply);
    case Recipient::other:
      break;
  }
  return false;
}

void start_control(const SetupPacket& setup, uint32_t now_ms) {
  abandon_control();
  ControlTransfer& control = device.control;
  control.setup = setup;
  control.receiver = nullptr;
  control.received = 0;
  control.last_progress_ms = now_ms;

  ControlReply reply = {nullptr, 0, Memory::ram};
  // The one stall point: every refused or unknown request ends here.
  if (!dispatch(setup, &reply)) {
    dcd_ep0_stall();
    return;
  }
  if (is_device_to_host(setup)) {
    control.data = reply.data;
    control.memory = reply.memory;
    control.remaining = reply.length < setup.length ? reply.length : setup.length;
    control.short_reply = control.remaining < setup.length;
    control.stage = Stage::data_in;
  } else if (setup.length > 0) {
    if (control.receiver == nullptr || setup.length > kControlBufferSize) {
      dcd_ep0_stall();
      return;
    }
    control.stage = Stage::data_out;
  } else {
    control.stage = Stage::status_in;
  }
}

void send_next_in_packet() {
  ControlTransfer& control = device.control;
  const uint8_t chunk =
      static_cast<uint8_t>(control.remaining < kEp0Size ? control.remaining : kEp0Size);
  dcd_ep0_in_send(control.data, chunk, control.memory);
  control.data += chunk;
  control.remaining = static_cast<uint16_t>(control.remaining - chunk);
  if (control.remaining > 0) return;
  // A reply shorter than wLength must end on a short packet (USB 2.0 5.5.3).
  control.stage = control.short_reply && chunk == kEp0Size ? Stage::data_in_zlp : Stage::status_out;
}

void finish_status_in() {
  if (device.address_pending) {
    dcd_enable_address();
    device.address_pending = false;
    device.state = device.address == 0 ? DeviceState::default_state : DeviceState::addressed;
  }
  device.control.stage = Stage::idle;
}

// One step of the transfer in progress; each case acts only once its bank is ready.
void advance_control(uint32_t now_ms) {
  ControlTransfer& control = device.control;
  const Stage before = control.stage;
  switch (control.stage) {
    case Stage::idle:
      return;
    case Stage::data_in:
    case Stage::data_in_zlp:
      if (dcd_ep0_out_received()) {
        // The host went to the status stage early, having read all it wanted.
        dcd_ep0_out_take(nullptr, 0);
        control.stage = Stage::idle;
      } else if (dcd_ep0_in_ready()) {
        if (control.stage == Stage::data_in) {
          send_next_in_packet();
        } else {
          dcd_ep0_in_send(nullptr, 0, Memory::ram);
          control.stage = Stage::status_out;
        }
      }
      break;
    case Stage::status_out:
      if (dcd_ep0_out_received()) {
        dcd_ep0_out_take(nullptr, 0);
        control.stage = Stage::idle;
      }
      break;
    case Stage::data_out:
      if (dcd_ep0_out_received()) {
        const uint8_t room = static_cast<uint8_t>(kControlBufferSize - control.received);
        const uint8_t length = dcd_ep0_out_take(device.buffer + control.received, room);
        control.received =
            static_cast<uint16_t>(control.received + (length < room ? length : room));
        if (control.received >= control.setup.length || length < kEp0Size) {
          if (control.receiver->control_complete(control.setup, device.buffer, control.received)) {
            control.stage = Stage::status_in;
          } else {
            dcd_ep0_stall();
            control.stage = Stage::idle;
          }
        }
        control.last_progress_ms = now_ms;
      }
      break;
    case Stage::status_in:
      if (dcd_ep0_in_ready()) {
        dcd_ep0_in_send(nullptr, 0, Memory::ram);
        control.stage = Stage::status_in_sent;
      }
      break;
    case Stage::status_in_sent:
      // TXINI again: the host has taken the zero-length packet, so the status stage is over.
      if (dcd_ep0_in_ready()) finish_status_in();
      break;
  }
  if (control.stage != before) {
    control.last_progress_ms = now_ms;
  } else if (control.stage != Stage::idle &&
             now_ms - control.last_progress_ms >= kControlStallTimeoutMs) {
    abandon_control();
  }
}

}  // namespace

void usbd_init() {
  device = UsbDevice{};
  device.state = DeviceState::powered;
  dcd_init();
}

void usbd_task(uint32_t now_ms) {
  for (DcdEvent event = dcd_event_get(); event != DcdEvent::none; event = dcd_event_get()) {
    switch (event) {
      case DcdEvent::bus_reset:
        on_bus_reset();
        break;
      case DcdEvent::suspend:
        device.suspended = true;
        break;
      case DcdEvent::resume:
        device.suspended = false;
        break;
      case DcdEvent::none:
        break;
    }
  }
  if (device.state == DeviceState::detached) return;
  // The transfer in progress moves first: SET_ADDRESS must finish its status stage before the
  // next SETUP (which comes to the new address) is taken.
  advance_control(now_ms);
  SetupPacket setup;
  if (dcd_setup_get(&setup)) {
    start_control(setup, now_ms);
    advance_control(now_ms);
  }
}

void usbd_disconnect() {
  dcd_disconnect();
  reset_drivers();
  abandon_control();
  device.state = DeviceState::detached;
  device.configuration = 0;
  device.suspended = false;
}

void usbd_connect() {
  device.state = DeviceState::powered;
  dcd_connect();
}

bool usbd_configured() {
  return configured();
}

bool usbd_suspended() {
  return device.suspended;
}

bool usbd_busy() {
  return device.control.stage != Stage::idle || dcd_work_pending();
}

uint8_t* usbd_control_buffer() {
  return device.buffer;
}

bool usbd_edpt_open_interrupt_in(uint8_t address, uint8_t size) {
  const uint8_t number = endpoint_number(address);
  USB_ASSERT((address & kDirectionIn) != 0 && number != 0 && number <= 4);
  USB_ASSERT(dcd_edpt_open_interrupt_in(number, size));
  device.open_in_endpoints = static_cast<uint8_t>(device.open_in_endpoints | 1 << number);
  return true;
}

void usbd_edpt_close(uint8_t address) {
  const uint8_t number = endpoint_number(address);
  dcd_edpt_close(number);
  device.open_in_endpoints = static_cast<uint8_t>(device.open_in_endpoints & ~(1 << number));
  device.halted_in_endpoints = static_cast<uint8_t>(device.halted_in_endpoints & ~(1 << number));
}

bool usbd_edpt_in_ready(uint8_t address) {
  return dcd_edpt_in_ready(endpoint_number(address));
}

void usbd_edpt_in_send(uint8_t address, const uint8_t* data, uint8_t length) {
  dcd_edpt_in_send(endpoint_number(address), data, length);
}

void usbd_edpt_wake_on_in_ready(uint8_t address) {
  dcd_edpt_wake_on_in_ready(endpoint_number(address));
}

bool usbd_edpt_stalled(uint8_t address) {
  return (device.halted_in_endpoints >> endpoint_number(address) & 1) != 0;
}

void usbd_note_assert_failure() {
  if (device.assert_failures < UINT16_MAX) ++device.assert_failures;
}

uint16_t usbd_assert_failures() {
  return device.assert_failures;
}

}  // namespace ballmouse
