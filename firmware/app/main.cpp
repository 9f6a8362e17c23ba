// The bridge's main loop: set up, then run the tasks over and over, sleeping between passes when
// nothing waits. Order matters for latency: the serial bytes are decoded and the report they
// produce goes into the IN bank in the same pass (docs/bridge.md §5).

#include <avr/interrupt.h>

#include "firmware/app/bridge.h"
#include "firmware/drivers/chip_id.h"
#include "firmware/drivers/clock.h"
#include "firmware/drivers/sleep.h"
#include "firmware/drivers/status_led.h"
#include "firmware/drivers/uart.h"
#include "firmware/drivers/watchdog.h"
#include "firmware/usb/hid_device.h"
#include "firmware/usb/usb_descriptors.h"
#include "firmware/usb/usbd.h"

namespace ballmouse {
namespace {

Bridge bridge;

// Bytes from the device, or USB work (a SETUP, a bus event, a control transfer under way, or the
// IN bank freed while a report waits for it).
bool work_waiting() {
  return uart_rx_available() || usbd_busy();
}

}  // namespace

uint8_t hid_get_report_cb(uint8_t report_type, uint8_t report_id, uint8_t* buffer,
                          uint8_t capacity) {
  return bridge.get_report(report_type, report_id, buffer, capacity);
}

bool hid_set_report_cb(uint8_t report_type, uint8_t report_id, const uint8_t* data,
                       uint8_t length) {
  return bridge.set_report(report_type, report_id, data, length);
}

void hid_configured_cb() {
  bridge.host_configured();
}

}  // namespace ballmouse

int main() {
  using namespace ballmouse;
  clock_init();
  status_led_init();
  uart_init();
  uint8_t chip_id[kChipIdLength];
  chip_id_read(chip_id);
  usb_descriptors_set_chip_id(chip_id);
  bridge.init(clock_ms());
  usbd_init();
  watchdog_start();
  sei();

  for (;;) {
    watchdog_kick();
    const uint32_t now_ms = clock_ms();
    bridge.serial_task(now_ms);
    bridge.report_task(now_ms);
    bridge.prepare_early_report();
    usbd_task(now_ms);
    bridge.upkeep_task(now_ms);
    if (bridge.report_waiting(now_ms)) hid_wake_when_ready();
    sleep_unless(work_waiting);
  }
}
