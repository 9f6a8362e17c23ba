#include "firmware/app/device_link.h"

#include "firmware/drivers/uart.h"

namespace ballmouse {

void DeviceLink::start(uint32_t now_ms) {
  uart_flush_tx();
  link_.start(false, now_ms);
}

DeviceLink::News DeviceLink::task(uint32_t now_ms) {
  LinkStep step;
  for (;;) {
    switch (link_.next(now_ms, uart_tx_free() >= kUartTxCapacity - 1, step)) {
      case LinkStep::Kind::set_line:
        uart_set_line(step.line);
        break;
      case LinkStep::Kind::send:
        uart_write(step.bytes, step.length);
        break;
      case LinkStep::Kind::stopped:
        return News::stopped;
      case LinkStep::Kind::gone:
        uart_flush_tx();
        return News::gone;
      case LinkStep::Kind::found:
      case LinkStep::Kind::not_found:
      case LinkStep::Kind::reinitialised:
        break;
      case LinkStep::Kind::wait:
        return News::none;
    }
  }
}

}  // namespace ballmouse
