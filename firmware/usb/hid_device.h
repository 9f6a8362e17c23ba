// The HID class driver (HID 1.11) of the bridge's one interface: the HID and report descriptors,
// GET/SET_REPORT (input, output and feature), GET/SET_IDLE, and the input reports on the
// interrupt IN endpoint. There is no boot protocol, so GET/SET_PROTOCOL STALL.
#pragma once

#include <stdint.h>

#include "firmware/usb/usbd.h"

namespace ballmouse {

extern const UsbClassDriver kHidClassDriver;

// The host is listening: configured, not suspended, the endpoint not halted.
bool hid_active();
// hid_active() and the IN bank is free: a report put in now goes out on the next poll.
bool hid_ready();
// Puts an input report (report ID first) into the IN bank; false when !hid_ready().
bool hid_report_send(const uint8_t* report, uint8_t length);
// A report waits for the bank: have the next poll's completion wake the CPU.
void hid_wake_when_ready();

// Written by the application:
// GET_REPORT: the report (ID first) into buffer; its length, or 0 to STALL.
uint8_t hid_get_report_cb(uint8_t report_type, uint8_t report_id, uint8_t* buffer,
                          uint8_t capacity);
// SET_REPORT: the report as received (ID first); false to STALL.
bool hid_set_report_cb(uint8_t report_type, uint8_t report_id, const uint8_t* data, uint8_t length);
// SET_CONFIGURATION has opened the endpoint: the host knows nothing of the current state yet.
void hid_configured_cb();

}  // namespace ballmouse
