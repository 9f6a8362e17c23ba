// The serial device as the bridge sees it: protocol/serial_link.h over USART1. The link's steps
// go out through drivers/uart.h; a device counted gone drops what is still queued for it.
#pragma once

#include <stdint.h>

#include "protocol/event.h"
#include "protocol/serial_link.h"

namespace ballmouse {

class DeviceLink {
 public:
  using State = SerialLink::State;

  // Starts probing at once.
  void start(uint32_t now_ms);
  // One byte from the device. `out` is cleared, then receives the events the byte completes
  // (none while the family is still open). Then note_events() with them: the caller may first
  // act on them (the report is due at once), the link's bookkeeping can wait that long.
  void on_byte(uint8_t byte, uint32_t now_ms, EventBuffer& out) {
    link_.on_byte(byte, now_ms, out);
  }
  void note_events(const EventBuffer& events, uint32_t now_ms) {
    link_.note_events(events, now_ms);
  }
  // What task() found that the reports must show.
  enum class News : uint8_t {
    none,
    stopped,  // went silent while moving: zero the motion
    gone,     // counted gone: zero the motion and release the buttons
  };
  // Carries out the link's steps.
  News task(uint32_t now_ms);
  void set_host_led(bool on) { link_.set_host_led(on); }
  // The bridge prepares the packet's report with it while the line is idle (docs/bridge.md §5
  // allows 100 us from the packet's last byte).
  bool predict_motion(uint8_t* completing_byte, int16_t canonical[kAxisCount]) {
    return link_.predict_motion(completing_byte, canonical);
  }

  State state() const { return link_.state(); }
  Family family() const { return link_.family(); }
  Model model() const { return link_.model(); }

 private:
  SerialLink link_;
};

}  // namespace ballmouse
