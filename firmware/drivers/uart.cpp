#include "firmware/drivers/uart.h"

#include <avr/interrupt.h>
#include <avr/io.h>
#include <util/atomic.h>

#include "firmware/board.h"
#include "firmware/drivers/gpio.h"

namespace ballmouse {
namespace {

// 16 MHz / (16 * 9600) - 1 = 103.2: 9615 baud, 0.2 % fast (datasheet table 18-12).
constexpr uint16_t kUbrr9600 = 103;

constexpr uint8_t kXon = 0x11;
constexpr uint8_t kXoff = 0x13;
constexpr uint32_t kXoffTimeoutMs = 2000;  // longer than the Spaceball's own 1.5 s (1.1)
constexpr uint32_t kCtsTimeoutMs = 500;

// Powers of two, so that the indices wrap with a mask.
constexpr uint8_t kRxCapacity = 64;
constexpr uint8_t kRxMask = kRxCapacity - 1;
constexpr uint8_t kTxMask = kUartTxCapacity - 1;
static_assert((kRxCapacity & kRxMask) == 0 && (kUartTxCapacity & kTxMask) == 0,
              "ring sizes must be powers of two");
// RTS drops with a quarter of the ring left and comes back with three quarters free.
constexpr uint8_t kRtsDropFree = kRxCapacity / 4;
constexpr uint8_t kRtsRaiseFree = kRxCapacity * 3 / 4;

enum class FlowControl : uint8_t { none, xon_xoff, rts_cts };

// One writer per index: the receive interrupt moves rx_head and the main loop rx_tail; the main
// loop moves tx_head and the transmit interrupt tx_tail. Single bytes need no locking.
uint8_t rx_ring[kRxCapacity];
volatile uint8_t rx_head;
volatile uint8_t rx_tail;
uint8_t tx_ring[kUartTxCapacity];
volatile uint8_t tx_head;
volatile uint8_t tx_tail;

volatile FlowControl flow;
volatile bool xoff_received;
volatile bool rts_dropped;
volatile bool cts_ignored;
// CTS has read asserted since the Magellan setting was chosen: the device drives the line, so it
// is obeyed from then on, however long it holds CTS off. Only a line that never asserted (a cable
// without it) is ever ignored.
bool cts_seen;

// Main-loop bookkeeping for the time-outs.
bool xoff_timing;
uint32_t xoff_since_ms;
bool cts_timing;
uint32_t cts_since_ms;

uint8_t rx_free() {
  return static_cast<uint8_t>(kRxMask - ((rx_head - rx_tail) & kRxMask));
}

bool tx_empty() {
  return tx_head == tx_tail;
}

bool may_send() {
  switch (flow) {
    case FlowControl::xon_xoff:
      return !xoff_received;
    case FlowControl::rts_cts:
      return cts_ignored || gpio_read(kCtsPin);
    case FlowControl::none:
      break;
  }
  return true;
}

void enable_transmit_interrupt() {
  ATOMIC_BLOCK(ATOMIC_RESTORESTATE) {
    UCSR1B = static_cast<uint8_t>(UCSR1B | 1 << UDRIE1);
  }
}

}  // namespace

void uart_init() {
  gpio_make_output(kDtrPin, true);
  gpio_make_output(kRtsPin, true);
  // Pulled up, an undriven PD7 (no receiver output wired to it) reads de-asserted, never asserted.
  gpio_make_input(kCtsPin, true);
  // docs/testing.md §5.3.3: the 16-bit write puts the high byte first, which simavr needs.
  UBRR1 = kUbrr9600;
  UCSR1A = 0;
  uart_set_line(LineSetting::spaceball_8n1_xonxoff);
  UCSR1B = 1 << RXCIE1 | 1 << RXEN1 | 1 << TXEN1;
}

void uart_set_line(LineSetting line) {
  const bool two_stop_bits = line == LineSetting::magellan_8n2_rtscts;
  ATOMIC_BLOCK(ATOMIC_RESTORESTATE) {
    UCSR1C = static_cast<uint8_t>(1 << UCSZ11 | 1 << UCSZ10 | (two_stop_bits ? 1 << USBS1 : 0));
    switch (line) {
      case LineSetting::spaceball_8n1_xonxoff:
        flow = FlowControl::xon_xoff;
        break;
      case LineSetting::magellan_8n2_rtscts:
        flow = FlowControl::rts_cts;
        break;
      case LineSetting::spaceorb_8n1_powered:
        flow = FlowControl::none;
        break;
    }
    xoff_received = false;
    cts_ignored = false;
    rts_dropped = false;
  }
  xoff_timing = false;
  cts_timing = false;
  if (line != LineSetting::magellan_8n2_rtscts) cts_seen = false;
  gpio_write(kDtrPin, true);
  gpio_write(kRtsPin, true);
  if (!tx_empty()) enable_transmit_interrupt();
}

bool uart_read(uint8_t* byte) {
  const uint8_t tail = rx_tail;
  if (tail == rx_head) return false;
  *byte = rx_ring[tail];
  rx_tail = static_cast<uint8_t>((tail + 1) & kRxMask);
  return true;
}

bool uart_rx_available() {
  return rx_tail != rx_head;
}

bool uart_write(const uint8_t* bytes, uint8_t length) {
  if (length > uart_tx_free()) return false;
  uint8_t head = tx_head;
  for (uint8_t i = 0; i < length; ++i) {
    tx_ring[head] = bytes[i];
    head = static_cast<uint8_t>((head + 1) & kTxMask);
  }
  tx_head = head;
  enable_transmit_interrupt();
  return true;
}

uint8_t uart_tx_free() {
  return static_cast<uint8_t>(kTxMask - ((tx_head - tx_tail) & kTxMask));
}

void uart_flush_tx() {
  ATOMIC_BLOCK(ATOMIC_RESTORESTATE) {
    tx_head = tx_tail;
  }
}

void uart_task(uint32_t now_ms) {
  if (xoff_received) {
    if (!xoff_timing) {
      xoff_timing = true;
      xoff_since_ms = now_ms;
    } else if (now_ms - xoff_since_ms >= kXoffTimeoutMs) {
      xoff_received = false;  // the XON was lost; the device resumes by itself anyway (1.1)
    }
  } else {
    xoff_timing = false;
  }

  if (flow == FlowControl::rts_cts) {
    if (gpio_read(kCtsPin)) {
      cts_seen = true;
      cts_ignored = false;
      cts_timing = false;
    } else if (!cts_seen && !tx_empty() && !cts_ignored) {
      if (!cts_timing) {
        cts_timing = true;
        cts_since_ms = now_ms;
      } else if (now_ms - cts_since_ms >= kCtsTimeoutMs) {
        cts_ignored = true;
      }
    }
    if (rts_dropped && rx_free() >= kRtsRaiseFree) {
      rts_dropped = false;
      gpio_write(kRtsPin, true);
    }
  }

  if (!tx_empty() && may_send()) enable_transmit_interrupt();
}

}  // namespace ballmouse

ISR(USART1_RX_vect) {
  using namespace ballmouse;
  const uint8_t status = UCSR1A;
  const uint8_t byte = UDR1;
  if ((status & 1 << FE1) != 0) return;

  if (flow == FlowControl::xon_xoff) {
    if (byte == kXoff) {
      xoff_received = true;
    } else if (byte == kXon) {
      xoff_received = false;
      if (!tx_empty()) UCSR1B = static_cast<uint8_t>(UCSR1B | 1 << UDRIE1);
    }
  }

  const uint8_t head = rx_head;
  const uint8_t next = static_cast<uint8_t>((head + 1) & kRxMask);
  if (next == rx_tail) return;  // full: the decoder resynchronises on the gap
  rx_ring[head] = byte;
  rx_head = next;

  if (flow == FlowControl::rts_cts && rx_free() < kRtsDropFree) {
    rts_dropped = true;
    gpio_write(kRtsPin, false);
  }
}

ISR(USART1_UDRE_vect) {
  using namespace ballmouse;
  const uint8_t tail = tx_tail;
  if (tail == tx_head || !may_send()) {
    UCSR1B = static_cast<uint8_t>(UCSR1B & ~(1 << UDRIE1));
    return;
  }
  UDR1 = tx_ring[tail];
  tx_tail = static_cast<uint8_t>((tail + 1) & kTxMask);
}
