#include <avr/interrupt.h>
#include <avr/io.h>
#include <avr/pgmspace.h>

#include "firmware/usb/dcd.h"

namespace ballmouse {
namespace {

// PLL lock takes about 100 us (datasheet 6.11); the bound only keeps a dead PLL from hanging
// start-up. simavr locks at once (docs/testing.md §5.6.9).
constexpr uint16_t kPllLockPolls = 20000;

// UECFG1X.EPSIZE codes: 8 << code bytes.
uint8_t size_code(uint8_t size) {
  uint8_t code = 0;
  while (code < 3 && (8u << code) < size)
    ++code;
  return code;
}

// Bus events, queued by the USB_GEN handler and taken by the main loop. One writer per index.
constexpr uint8_t kEventCapacity = 4;
DcdEvent events[kEventCapacity];
volatile uint8_t event_head;
volatile uint8_t event_tail;

// Endpoints whose TXINE is on because the main loop waits for their bank.
volatile uint8_t wake_armed;

void push_event(DcdEvent event) {
  const uint8_t head = event_head;
  const uint8_t next = static_cast<uint8_t>((head + 1) % kEventCapacity);
  if (next == event_tail) return;  // the core is behind; it drops to the default state anyway
  events[head] = event;
  event_head = next;
}

// Datasheet 22.5: EP0 is set up again after every bus reset, in the EORSTI handler.
void configure_ep0() {
  UENUM = 0;
  UECONX = 1 << EPEN;
  UECFG0X = 0;                          // control, OUT direction
  UECFG1X = 3 << EPSIZE0 | 1 << ALLOC;  // 64 bytes, one bank
  UEIENX = 1 << RXSTPE;
}

void select(uint8_t number) {
  UENUM = number;
}

}  // namespace

void dcd_init() {
  UHWCON = 1 << UVREGE;
  USBCON = 1 << USBE | 1 << FRZCLK | 1 << OTGPADE;
  PLLCSR = 1 << PINDIV;  // 16 MHz crystal halved to the PLL's 8 MHz input
  PLLCSR = 1 << PINDIV | 1 << PLLE;
  for (uint16_t polls = 0; polls < kPllLockPolls && (PLLCSR & 1 << PLOCK) == 0; ++polls) {
  }
  USBCON = 1 << USBE | 1 << OTGPADE;  // clock unfrozen
  UDCON = 0;                          // full speed; attach does the rest (docs/testing.md §5.6.1)
  UDINT = 0;
  UDIEN = 1 << EORSTE | 1 << SUSPE;
  dcd_connect();
}

void dcd_disconnect() {
  UDCON = static_cast<uint8_t>(UDCON | 1 << DETACH);
}

void dcd_connect() {
  UDCON = static_cast<uint8_t>(UDCON & ~(1 << DETACH));
}

DcdEvent dcd_event_get() {
  const uint8_t tail = event_tail;
  if (tail == event_head) return DcdEvent::none;
  const DcdEvent event = events[tail];
  event_tail = static_cast<uint8_t>((tail + 1) % kEventCapacity);
  return event;
}

bool dcd_work_pending() {
  if (event_tail != event_head) return true;
  select(0);
  if ((UEINTX & 1 << RXSTPI) != 0) return true;
  const uint8_t armed = wake_armed;
  for (uint8_t number = 1; armed >> number != 0; ++number) {
    if ((armed >> number & 1) == 0) continue;
    select(number);
    if ((UEINTX & 1 << TXINI) != 0) return true;
  }
  return false;
}

bool dcd_setup_get(SetupPacket* setup) {
  select(0);
  if ((UEINTX & 1 << RXSTPI) == 0) return false;
  // docs/testing.md §5.6.9: all eight bytes are read, or the rest would stay in the bank.
  uint8_t* bytes = reinterpret_cast<uint8_t*>(setup);
  for (uint8_t i = 0; i < sizeof(SetupPacket); ++i)
    bytes[i] = UEDATX;
  UEINTX = static_cast<uint8_t>(UEINTX & ~(1 << RXSTPI));
  UEIENX = static_cast<uint8_t>(UEIENX | 1 << RXSTPE);
  return true;
}

bool dcd_ep0_in_ready() {
  select(0);
  return (UEINTX & 1 << TXINI) != 0;
}

void dcd_ep0_in_send(const uint8_t* data, uint8_t length, Memory memory) {
  select(0);
  for (uint8_t i = 0; i < length; ++i) {
    UEDATX = memory == Memory::flash ? pgm_read_byte(data + i) : data[i];
  }
  UEINTX = static_cast<uint8_t>(UEINTX & ~(1 << TXINI));
}

bool dcd_ep0_out_received() {
  select(0);
  return (UEINTX & 1 << RXOUTI) != 0;
}

uint8_t dcd_ep0_out_take(uint8_t* data, uint8_t capacity) {
  select(0);
  const uint8_t length = UEBCLX;
  for (uint8_t i = 0; i < length; ++i) {
    const uint8_t byte = UEDATX;
    if (i < capacity) data[i] = byte;
  }
  UEINTX = static_cast<uint8_t>(UEINTX & ~(1 << RXOUTI));
  return length;
}

void dcd_ep0_stall() {
  select(0);
  UECONX = 1 << STALLRQ | 1 << EPEN;
}

void dcd_set_address(uint8_t address) {
  UDADDR = address & 0x7F;
}

void dcd_enable_address() {
  UDADDR = static_cast<uint8_t>(UDADDR | 1 << ADDEN);
}

bool dcd_edpt_open_interrupt_in(uint8_t number, uint8_t size) {
  select(number);
  UECONX = 1 << EPEN;
  UECFG0X = 1 << EPTYPE1 | 1 << EPTYPE0 | 1 << EPDIR;                       // interrupt, IN
  UECFG1X = static_cast<uint8_t>(size_code(size) << EPSIZE0 | 1 << ALLOC);  // single bank
  return (UESTA0X & 1 << CFGOK) != 0;
}

void dcd_edpt_close(uint8_t number) {
  select(number);
  UEIENX = 0;
  UECONX = 0;
  UECFG1X = 0;
  wake_armed = static_cast<uint8_t>(wake_armed & ~(1 << number));
}

bool dcd_edpt_in_ready(uint8_t number) {
  select(number);
  return (UECONX & 1 << EPEN) != 0 && (UEINTX & 1 << TXINI) != 0;
}

void dcd_edpt_in_send(uint8_t number, const uint8_t* data, uint8_t length) {
  select(number);
  UEINTX = static_cast<uint8_t>(UEINTX & ~(1 << TXINI));
  for (uint8_t i = 0; i < length; ++i)
    UEDATX = data[i];
  // FIFOCON stays set while the bytes go in, so the host is NAKed until the packet is whole.
  UEINTX = static_cast<uint8_t>(UEINTX & ~(1 << FIFOCON));
}

void dcd_edpt_wake_on_in_ready(uint8_t number) {
  select(number);
  wake_armed = static_cast<uint8_t>(wake_armed | 1 << number);
  UEIENX = static_cast<uint8_t>(UEIENX | 1 << TXINE);
}

// UECONX is written whole, never read-modified: simavr applies STALLRQC then STALLRQ from one
// write, so a STALLRQ read back and written again would undo the clear.
void dcd_edpt_stall(uint8_t number) {
  select(number);
  UECONX = 1 << STALLRQ | 1 << EPEN;
}

void dcd_edpt_clear_stall(uint8_t number) {
  select(number);
  UECONX = 1 << STALLRQC | 1 << EPEN;
  UERST = static_cast<uint8_t>(1 << number);
  UERST = 0;
  UECONX = 1 << RSTDT | 1 << EPEN;
}

}  // namespace ballmouse

// Bus events. Flags are cleared by read-modify-write: simavr keeps UDINT as plain memory, where
// writing ones would set flags (docs/testing.md §5.6.8).
ISR(USB_GEN_vect) {
  using namespace ballmouse;
  const uint8_t saved_endpoint = UENUM;
  const uint8_t flags = UDINT;
  const uint8_t enabled = UDIEN;
  if ((flags & enabled & 1 << EORSTI) != 0) {
    UDINT = static_cast<uint8_t>(UDINT & ~(1 << EORSTI));
    UDADDR = 0;
    configure_ep0();
    wake_armed = 0;
    push_event(DcdEvent::bus_reset);
  }
  if ((flags & enabled & 1 << SUSPI) != 0) {
    UDINT = static_cast<uint8_t>(UDINT & ~(1 << SUSPI | 1 << WAKEUPI));
    UDIEN = static_cast<uint8_t>((UDIEN & ~(1 << SUSPE)) | 1 << WAKEUPE);
    push_event(DcdEvent::suspend);
  }
  if ((flags & enabled & 1 << WAKEUPI) != 0) {
    UDINT = static_cast<uint8_t>(UDINT & ~(1 << WAKEUPI | 1 << SUSPI));
    UDIEN = static_cast<uint8_t>((UDIEN & ~(1 << WAKEUPE)) | 1 << SUSPE);
    push_event(DcdEvent::resume);
  }
  UENUM = saved_endpoint;
}

// Endpoint events only wake the main loop, which does the work: the handler turns off the enable
// whose flag it found, so a flag left set cannot call it again (docs/testing.md §5.6.7).
ISR(USB_COM_vect) {
  using namespace ballmouse;
  const uint8_t saved_endpoint = UENUM;
  UENUM = 0;
  if ((UEINTX & 1 << RXSTPI) != 0) UEIENX = static_cast<uint8_t>(UEIENX & ~(1 << RXSTPE));
  const uint8_t armed = wake_armed;
  for (uint8_t number = 1; armed >> number != 0; ++number) {
    if ((armed >> number & 1) == 0) continue;
    UENUM = number;
    if ((UEINTX & 1 << TXINI) != 0) {
      UEIENX = static_cast<uint8_t>(UEIENX & ~(1 << TXINE));
      wake_armed = static_cast<uint8_t>(wake_armed & ~(1 << number));
    }
  }
  UENUM = saved_endpoint;
}
