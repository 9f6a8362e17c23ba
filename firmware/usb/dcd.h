// The port: the ATmega32U4's USB device controller (datasheet chapters 21-22), and the only code
// that touches its registers. The core above it sees no register: bus events come up through
// dcd_event_get(), and EP0 and the interrupt endpoints are driven through the calls below.
//
// Written to run on silicon and in simavr 1.6 alike (docs/testing.md §5.7): flags are cleared by
// read-modify-write, no interrupt is expected to come back while its flag stays set, endpoints
// are numbered 1 to 4 at most, single-banked and at most 64 bytes. Nothing here waits on the
// host: every call returns at once, and the core polls.
#pragma once

#include <stdint.h>

#include "firmware/usb/usb_types.h"

namespace ballmouse {

constexpr uint8_t kEp0Size = 64;

enum class DcdEvent : uint8_t { none, bus_reset, suspend, resume };

// Where the bytes of an IN packet are read from: RAM, or program memory (descriptors).
enum class Memory : uint8_t { ram, flash };

// Pad regulator, PLL for the 16 MHz crystal, clock unfrozen, bus-event interrupts on; attaches.
void dcd_init();
// Drops off the bus (the host sees the device unplugged) until dcd_connect().
void dcd_disconnect();
void dcd_connect();

// The oldest bus event the interrupt handlers queued (bus reset, suspend, resume), or none.
DcdEvent dcd_event_get();
// True when a SETUP or a bus event waits for the core (what wakes it from sleep).
bool dcd_work_pending();

// Copies a waiting SETUP packet and acknowledges it; false when none waits. A new SETUP
// abandons whatever EP0 transfer was in progress.
bool dcd_setup_get(SetupPacket* setup);
// The EP0 IN bank is free for the next packet of a data or status stage.
bool dcd_ep0_in_ready();
// Puts up to kEp0Size bytes into the EP0 IN bank and releases it to the host (0 bytes: a
// zero-length packet).
void dcd_ep0_in_send(const uint8_t* data, uint8_t length, Memory memory);
// A packet from the host (data stage, or the zero-length status stage) waits in EP0.
bool dcd_ep0_out_received();
// Copies the waiting EP0 OUT packet (at most capacity bytes), releases the bank and returns the
// packet's length.
uint8_t dcd_ep0_out_take(uint8_t* data, uint8_t capacity);
// Answers the current control transfer with STALL; the next SETUP clears it.
void dcd_ep0_stall();

// Stores the address SET_ADDRESS gave, without enabling it.
void dcd_set_address(uint8_t address);
// Enables the stored address: called once the status stage of SET_ADDRESS has gone out
// (datasheet 22.7).
void dcd_enable_address();

// Configures an interrupt IN endpoint of `size` bytes (8, 16, 32 or 64); false if the
// controller rejects the configuration.
bool dcd_edpt_open_interrupt_in(uint8_t number, uint8_t size);
void dcd_edpt_close(uint8_t number);
// The IN bank is free: the host has taken the last packet.
bool dcd_edpt_in_ready(uint8_t number);
// Puts a packet into the free IN bank and releases it to the host.
void dcd_edpt_in_send(uint8_t number, const uint8_t* data, uint8_t length);
// Arranges for the interrupt handler to wake the CPU once the IN bank is free again.
void dcd_edpt_wake_on_in_ready(uint8_t number);
void dcd_edpt_stall(uint8_t number);
// Clears a halt and resets the data toggle (USB 2.0 9.4.5).
void dcd_edpt_clear_stall(uint8_t number);

}  // namespace ballmouse
