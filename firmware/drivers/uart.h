// USART1 to the serial device at 9600 baud (docs/protocols.md §0): received bytes go by
// interrupt into a ring that the main loop drains, and queued bytes go out by interrupt under the
// line setting's flow control. The handshake lines are GPIOs (board.h).
//
// | line setting         | frame | flow control                                               |
// |----------------------|-------|------------------------------------------------------------|
// | spaceball_8n1_xonxoff| 8N1   | XOFF from the device holds the output until XON, or 2 s     |
// | magellan_8n2_rtscts  | 8N2   | output only while CTS is asserted; a CTS that has not been  |
// |                      |       | asserted since the setting was chosen is ignored after      |
// |                      |       | 500 ms (a cable without it); RTS drops while the ring is    |
// |                      |       | three-quarters full                                         |
// | spaceorb_8n1_powered | 8N1   | none                                                        |
//
// DTR and RTS are asserted in every setting, as a PC's open port has them: they power a SpaceOrb
// (docs/protocols.md §3.1) and tell the other devices the bridge is there. Bytes with a framing
// error (line noise, a break) are dropped here; everything else goes to the decoders, XON and
// XOFF included (they discard them).
#pragma once

#include <stdint.h>

#include "protocol/prober.h"

namespace ballmouse {

constexpr uint8_t kUartTxCapacity = 32;

// 9600 baud, the Spaceball setting, receiver on.
void uart_init();
void uart_set_line(LineSetting line);

// Takes the oldest received byte; false when none is waiting.
bool uart_read(uint8_t* byte);
bool uart_rx_available();

// Queues all of bytes, or nothing when they do not fit.
bool uart_write(const uint8_t* bytes, uint8_t length);
uint8_t uart_tx_free();
// Drops what is queued and not yet sent (the device it was meant for is gone).
void uart_flush_tx();

// Flow-control time-outs, and the restart of output that flow control held.
void uart_task(uint32_t now_ms);

}  // namespace ballmouse
