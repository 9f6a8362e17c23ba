// The device core: bus reset, suspend and resume, enumeration, and every EP0 control transfer,
// with the standard requests handled here and the rest handed to the class driver that owns the
// interface. Transfers run as a state machine that usbd_task() advances from the main loop, so
// the loop never waits on the host.
//
// Request handlers return false to refuse: the core then STALLs, in one place. USB_VERIFY gives
// up on input from the host we do not accept; USB_ASSERT gives up on a broken invariant of our
// own and counts it (usbd_assert_failures), which the application shows as an error.
#pragma once

#include <stdint.h>

#include "firmware/usb/dcd.h"
#include "firmware/usb/usb_types.h"

#define USB_VERIFY(condition)       \
  do {                              \
    if (!(condition)) return false; \
  } while (0)

#define USB_ASSERT(condition)                  \
  do {                                         \
    if (!(condition)) {                        \
      ::ballmouse::usbd_note_assert_failure(); \
      return false;                            \
    }                                          \
  } while (0)

namespace ballmouse {

// The answer to a control request.
// - device-to-host: `data` and `length` are the data stage (the core sends at most wLength);
// - host-to-device with a data stage: the core receives up to kControlBufferSize bytes into
//   usbd_control_buffer() and then calls the driver's control_complete;
// - host-to-device without data: the status stage follows at once.
struct ControlReply {
  const uint8_t* data;
  uint16_t length;
  Memory memory;
};

constexpr uint8_t kControlBufferSize = kEp0Size;

// An interrupt IN endpoint of an interface: its address (0x80 | number) and packet size.
struct UsbEndpoint {
  uint8_t address;
  uint8_t size;
};

// What the core asks of a class driver (one per interface).
struct UsbClassDriver {
  // Bus reset or deconfiguration: forget the endpoints and any state tied to the host.
  void (*reset)();
  // SET_CONFIGURATION: open the interface's endpoint, the one its descriptors declare; false if
  // that failed.
  bool (*open)(const UsbEndpoint& in_endpoint);
  // A request to the class's interface (standard GET_DESCRIPTOR of its class descriptors, or a
  // class request); false to STALL.
  bool (*control_request)(const SetupPacket& setup, ControlReply* reply);
  // The data stage of a host-to-device request has arrived; false to STALL the status stage.
  bool (*control_complete)(const SetupPacket& setup, const uint8_t* data, uint16_t length);
};

// One interface of the configuration: the class driver that owns it and its endpoint.
struct UsbInterface {
  const UsbClassDriver* driver;
  UsbEndpoint in_endpoint;
};

// Written by the descriptors file (usb_descriptors.cpp), so that the core names no class:
// the descriptor of the given type and index for GET_DESCRIPTOR (false when there is none), and
// the configuration's interfaces by interface number.
bool usbd_descriptor_cb(uint8_t type, uint8_t index, ControlReply* reply);
extern const UsbInterface kUsbInterfaces[];
extern const uint8_t kUsbInterfaceCount;

// Starts the controller and attaches.
void usbd_init();
void usbd_task(uint32_t now_ms);

// Drop off the bus and come back (new descriptors are read on the next enumeration).
void usbd_disconnect();
void usbd_connect();

bool usbd_configured();
bool usbd_suspended();
// A control transfer is under way, or the port has work waiting: keep polling.
bool usbd_busy();

// A 64-byte scratch buffer for RAM replies and received data stages.
uint8_t* usbd_control_buffer();

// For the class driver: the interrupt endpoints, through the core.
bool usbd_edpt_open_interrupt_in(uint8_t address, uint8_t size);
void usbd_edpt_close(uint8_t address);
bool usbd_edpt_in_ready(uint8_t address);
void usbd_edpt_in_send(uint8_t address, const uint8_t* data, uint8_t length);
void usbd_edpt_wake_on_in_ready(uint8_t address);
// The host has halted the endpoint (SET_FEATURE(ENDPOINT_HALT)) and not yet cleared it.
bool usbd_edpt_stalled(uint8_t address);

void usbd_note_assert_failure();
uint16_t usbd_assert_failures();

}  // namespace ballmouse
