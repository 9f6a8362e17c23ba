#include "firmware/usb/hid_device.h"

namespace ballmouse {
namespace {

struct HidInterface {
  bool open;
  UsbEndpoint in;     // given by open()
  uint8_t idle_rate;  // SET_IDLE's duration, 4 ms units; stored and read back only
};

HidInterface hidd;

void hidd_reset() {
  if (hidd.open) usbd_edpt_close(hidd.in.address);
  hidd.open = false;
  hidd.idle_rate = 0;  // HID 1.11 7.2.4: 0 (report only on change) for a non-keyboard
}

bool hidd_open(const UsbEndpoint& in_endpoint) {
  USB_ASSERT(usbd_edpt_open_interrupt_in(in_endpoint.address, in_endpoint.size));
  hidd.in = in_endpoint;
  hidd.open = true;
  hid_configured_cb();
  return true;
}

bool hidd_class_request(const SetupPacket& setup, ControlReply* reply) {
  uint8_t* buffer = usbd_control_buffer();
  switch (setup.request) {
    case kHidGetReport: {
      USB_VERIFY(is_device_to_host(setup));
      const uint8_t length =
          hid_get_report_cb(value_high(setup), value_low(setup), buffer, kControlBufferSize);
      USB_VERIFY(length > 0);
      *reply = ControlReply{buffer, length, Memory::ram};
      return true;
    }
    case kHidSetReport:
      // The report arrives in the data stage: hidd_control_complete.
      USB_VERIFY(!is_device_to_host(setup) && setup.length > 0);
      return true;
    case kHidGetIdle:
      USB_VERIFY(is_device_to_host(setup));
      buffer[0] = hidd.idle_rate;
      *reply = ControlReply{buffer, 1, Memory::ram};
      return true;
    case kHidSetIdle:
      USB_VERIFY(!is_device_to_host(setup) && setup.length == 0);
      hidd.idle_rate = value_high(setup);
      return true;
    default:
      return false;
  }
}

bool hidd_control_request(const SetupPacket& setup, ControlReply* reply) {
  if (request_kind(setup) == RequestKind::standard) {
    USB_VERIFY(setup.request == kGetDescriptor && is_device_to_host(setup));
    const uint8_t type = value_high(setup);
    USB_VERIFY(type == kHidDescriptorType || type == kReportDescriptorType);
    return usbd_descriptor_cb(type, value_low(setup), reply);
  }
  return hidd_class_request(setup, reply);
}

bool hidd_control_complete(const SetupPacket& setup, const uint8_t* data, uint16_t length) {
  USB_VERIFY(setup.request == kHidSetReport && length <= kControlBufferSize);
  return hid_set_report_cb(value_high(setup), value_low(setup), data, static_cast<uint8_t>(length));
}

}  // namespace

const UsbClassDriver kHidClassDriver = {hidd_reset, hidd_open, hidd_control_request,
                                        hidd_control_complete};

bool hid_active() {
  return hidd.open && usbd_configured() && !usbd_suspended() && !usbd_edpt_stalled(hidd.in.address);
}

bool hid_ready() {
  return hid_active() && usbd_edpt_in_ready(hidd.in.address);
}

bool hid_report_send(const uint8_t* report, uint8_t length) {
  if (!hid_ready() || length > hidd.in.size) return false;
  usbd_edpt_in_send(hidd.in.address, report, length);
  return true;
}

void hid_wake_when_ready() {
  usbd_edpt_wake_on_in_ready(hidd.in.address);
}

}  // namespace ballmouse
