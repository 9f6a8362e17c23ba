#include "usb_host.h"

#include <array>

extern "C" {
#include <avr_usb.h>
}

namespace ballmouse::sim {

namespace {

// USB controller registers (ATmega32U4 datasheet 21-22), data-space addresses.
constexpr std::uint16_t kUsbsta = 0xD9;
constexpr std::uint16_t kUdcon = 0xE0;
constexpr std::uint16_t kUdint = 0xE1;
constexpr std::uint16_t kUdien = 0xE2;
constexpr std::uint16_t kUdaddr = 0xE3;
constexpr std::uint16_t kUdfnuml = 0xE4;
constexpr std::uint16_t kUdfnumh = 0xE5;
constexpr std::uint16_t kUeintx = 0xE8;
constexpr std::uint16_t kUenum = 0xE9;
constexpr std::uint16_t kUeconx = 0xEB;

constexpr std::uint8_t kVbus = 1 << 0;     // USBSTA
constexpr std::uint8_t kDetach = 1 << 0;   // UDCON
constexpr std::uint8_t kSofi = 1 << 2;     // UDINT, UDIEN (SOFE)
constexpr std::uint8_t kAdden = 1 << 7;    // UDADDR
constexpr std::uint8_t kTxini = 1 << 0;    // UEINTX
constexpr std::uint8_t kRxstpi = 1 << 3;   // UEINTX
constexpr std::uint8_t kFifocon = 1 << 7;  // UEINTX
constexpr std::uint8_t kEpen = 1 << 0;     // UECONX

constexpr std::uint8_t kUsbGeneralVector = 10;  // USB_GEN (docs/testing.md §5.1)
// docs/testing.md §5.6.4: the model has endpoints 0-4 and aborts the process beyond.
constexpr std::uint8_t kModelEndpoints = 5;
constexpr std::size_t kBankSize = 64;  // 6.6

// The model NAKs an IN token while TXINI or FIFOCON is set (docs/testing.md §5.4.2).
bool in_bank_readable(std::uint8_t ueintx) {
  return !(ueintx & kTxini) && !(ueintx & kFifocon);
}

}  // namespace

const char* outcome_name(Outcome outcome) {
  switch (outcome) {
    case Outcome::ok:
      return "ok";
    case Outcome::stall:
      return "STALL";
    case Outcome::timeout:
      return "timeout (NAK until the deadline)";
    case Outcome::not_configured:
      return "endpoint not configured";
  }
  return "?";
}

UsbHost::UsbHost(Board& board) : board_(board) {
  avr_t* avr = board_.avr();
  avr->data[kUsbsta] |= kVbus;
  board_.observe_writes(kUdcon, [this](const Board::RegisterWrite& write) {
    const bool was_detached = write.before & kDetach;
    const bool detached = write.after & kDetach;
    if (was_detached && !detached) {
      attached_ = true;
      ++attach_count_;
      attached_at_ = board_.now();
    } else if (!was_detached && detached) {
      attached_ = false;
      ++detach_count_;
      forget_device();
    }
  });
  board_.observe_writes(kUeintx, [this](const Board::RegisterWrite& write) {
    const std::uint8_t endpoint = board_.avr()->data[kUenum];
    if (endpoint == 0 || endpoint >= kModelEndpoints) return;
    if (!in_bank_readable(write.before) && in_bank_readable(write.after)) {
      released_[endpoint].push_back(board_.now());
    }
  });
  board_.observe_writes(kUdaddr, [this](const Board::RegisterWrite& write) {
    if (!(write.before & kAdden) && (write.after & kAdden)) address_enabled_at_ = board_.now();
  });
  board_.on_reset([this] {
    if (attached_) ++detach_count_;
    attached_ = false;
    forget_device();
    // The USB module clears USBSTA after this hook; VBUS goes back on before the next step.
    board_.at(board_.now(), [this] { board_.avr()->data[kUsbsta] |= kVbus; });
  });
  board_.every(kFrame, [this] {
    frame();
    return true;
  });
}

void UsbHost::forget_device() {
  polling_ = false;
  ep0_size_ = 64;
  for (auto& releases : released_)
    releases.clear();
}

void UsbHost::bus_reset() {
  forget_device();
  avr_ioctl(board_.avr(), AVR_IOCTL_USB_RESET, nullptr);
}

// docs/testing.md §5.6.1, §5.6.2: VBUS held on, and the SOF the model does not generate.
void UsbHost::frame() {
  avr_t* avr = board_.avr();
  avr->data[kUsbsta] |= kVbus;
  if (!attached_) return;
  ++frame_number_;
  avr->data[kUdfnuml] = static_cast<std::uint8_t>(frame_number_ & 0xFF);
  avr->data[kUdfnumh] = static_cast<std::uint8_t>((frame_number_ >> 8) & 0x07);
  avr->data[kUdint] |= kSofi;
  if (avr->data[kUdien] & kSofi) raise_general_interrupt();
  if (polling_) {
    InputReport report;
    if (poll_now(poll_endpoint_, &report) == Outcome::ok) reports_.push_back(std::move(report));
  }
}

void UsbHost::raise_general_interrupt() {
  avr_t* avr = board_.avr();
  for (std::uint8_t i = 0; i < avr->interrupts.vector_count; ++i) {
    avr_int_vector_t* vector = avr->interrupts.vector[i];
    if (vector && vector->vector == kUsbGeneralVector) avr_raise_interrupt(avr, vector);
  }
}

// Reads a register of `endpoint` the way the firmware would after selecting it, and puts UENUM
// back: nothing the firmware can see changes between its two instructions.
std::uint8_t UsbHost::endpoint_register(std::uint8_t endpoint, std::uint16_t address) {
  avr_t* avr = board_.avr();
  const std::uint8_t selected = avr->data[kUenum];
  avr->data[kUenum] = endpoint;
  const std::uint8_t value = board_.read_register(address);
  avr->data[kUenum] = selected;
  return value;
}

bool UsbHost::endpoint_enabled(std::uint8_t endpoint) {
  return endpoint_register(endpoint, kUeconx) & kEpen;
}

int UsbHost::transfer(std::uint32_t request, std::uint8_t pipe, std::uint8_t* buffer,
                      std::uint32_t* size) {
  avr_io_usb io{pipe, *size, buffer};
  const int result = avr_ioctl(board_.avr(), request, &io);
  *size = io.sz;
  return result;
}

Outcome UsbHost::send_setup(const SetupPacket& setup, Cycles deadline) {
  // Until the firmware has configured EP0 after a reset, a SETUP goes unanswered.
  if (!board_.run_until([this] { return attached_ && endpoint_enabled(0); }, deadline)) {
    return Outcome::not_configured;
  }
  std::array<std::uint8_t, 8> packet = {
      setup.request_type,
      setup.request,
      static_cast<std::uint8_t>(setup.value & 0xFF),
      static_cast<std::uint8_t>(setup.value >> 8),
      static_cast<std::uint8_t>(setup.index & 0xFF),
      static_cast<std::uint8_t>(setup.index >> 8),
      static_cast<std::uint8_t>(setup.length & 0xFF),
      static_cast<std::uint8_t>(setup.length >> 8),
  };
  std::uint32_t size = packet.size();
  return transfer(AVR_IOCTL_USB_SETUP, 0, packet.data(), &size) == AVR_IOCTL_USB_OK
             ? Outcome::ok
             : Outcome::not_configured;
}

Outcome UsbHost::wait_in(std::uint8_t pipe, std::vector<std::uint8_t>& data, Cycles deadline) {
  std::array<std::uint8_t, kBankSize> buffer{};
  for (;;) {
    if (!attached_ || !endpoint_enabled(pipe & 0x7F)) return Outcome::not_configured;
    std::uint32_t size = 0;
    const int result = transfer(AVR_IOCTL_USB_READ, pipe, buffer.data(), &size);
    if (result == AVR_IOCTL_USB_OK) {
      data.assign(buffer.begin(), buffer.begin() + std::min<std::size_t>(size, kBankSize));
      return Outcome::ok;
    }
    if (result == AVR_IOCTL_USB_STALL) return Outcome::stall;
    if (result != AVR_IOCTL_USB_NAK) return Outcome::not_configured;
    if (board_.now() >= deadline || !board_.step()) return Outcome::timeout;
  }
}

Outcome UsbHost::wait_out(std::uint8_t pipe, const std::uint8_t* data, std::uint32_t size,
                          Cycles deadline) {
  std::array<std::uint8_t, kBankSize> buffer{};
  for (;;) {
    if (!attached_ || !endpoint_enabled(pipe & 0x7F)) return Outcome::not_configured;
    // Silicon NAKs an OUT packet on EP0 while the SETUP packet is unread (RXSTPI set); the
    // model would copy it over the SETUP bytes, so the host waits for the firmware here.
    if (pipe == 0 && (endpoint_register(0, kUeintx) & kRxstpi)) {
      if (board_.now() >= deadline || !board_.step()) return Outcome::timeout;
      continue;
    }
    std::copy(data, data + size, buffer.begin());
    std::uint32_t sent = size;
    const int result = transfer(AVR_IOCTL_USB_WRITE, pipe, buffer.data(), &sent);
    if (result == AVR_IOCTL_USB_OK) return Outcome::ok;
    if (result == AVR_IOCTL_USB_STALL) return Outcome::stall;
    if (result != AVR_IOCTL_USB_NAK) return Outcome::not_configured;
    if (board_.now() >= deadline || !board_.step()) return Outcome::timeout;
  }
}

ControlResult UsbHost::control_read(const SetupPacket& setup, Cycles timeout) {
  const Cycles deadline = board_.now() + timeout;
  ControlResult result;
  result.outcome = send_setup(setup, deadline);
  while (result.ok() && result.data.size() < setup.length) {
    std::vector<std::uint8_t> packet;
    result.outcome = wait_in(0x80, packet, deadline);
    if (!result.ok()) return result;
    result.data.insert(result.data.end(), packet.begin(), packet.end());
    if (packet.size() < ep0_size_) break;  // a short packet ends the data stage
  }
  if (result.ok()) result.outcome = wait_out(0x00, nullptr, 0, deadline);
  return result;
}

ControlResult UsbHost::control_read_abandoned(const SetupPacket& setup, int packets,
                                              Cycles timeout) {
  const Cycles deadline = board_.now() + timeout;
  ControlResult result;
  result.outcome = send_setup(setup, deadline);
  for (int i = 0; i < packets && result.ok(); ++i) {
    std::vector<std::uint8_t> packet;
    result.outcome = wait_in(0x80, packet, deadline);
    result.data.insert(result.data.end(), packet.begin(), packet.end());
  }
  return result;
}

ControlResult UsbHost::control_write(const SetupPacket& setup,
                                     const std::vector<std::uint8_t>& data, Cycles timeout) {
  const Cycles deadline = board_.now() + timeout;
  ControlResult result;
  result.outcome = send_setup(setup, deadline);
  for (std::size_t offset = 0; result.ok() && offset < data.size(); offset += ep0_size_) {
    const std::size_t size = std::min<std::size_t>(ep0_size_, data.size() - offset);
    result.outcome =
        wait_out(0x00, data.data() + offset, static_cast<std::uint32_t>(size), deadline);
  }
  if (!result.ok()) return result;
  std::vector<std::uint8_t> status;
  result.outcome = wait_in(0x80, status, deadline);
  if (result.ok()) last_status_stage_at_ = board_.now();
  return result;
}

void UsbHost::start_polling(std::uint8_t endpoint_address) {
  poll_endpoint_ = endpoint_address;
  polling_ = true;
}

void UsbHost::stop_polling() {
  polling_ = false;
}

std::vector<InputReport> UsbHost::take_reports() {
  std::vector<InputReport> taken(reports_.begin(), reports_.end());
  reports_.clear();
  return taken;
}

Outcome UsbHost::poll_now(std::uint8_t endpoint_address, InputReport* report) {
  const std::uint8_t endpoint = endpoint_address & 0x7F;
  if (endpoint == 0 || endpoint >= kModelEndpoints || !attached_ || !endpoint_enabled(endpoint)) {
    return Outcome::not_configured;
  }
  std::array<std::uint8_t, kBankSize> buffer{};
  std::uint32_t size = 0;
  const int result = transfer(AVR_IOCTL_USB_READ, static_cast<std::uint8_t>(0x80 | endpoint),
                              buffer.data(), &size);
  if (result == AVR_IOCTL_USB_STALL) {
    ++stalls_;
    return Outcome::stall;
  }
  if (result == AVR_IOCTL_USB_NAK) return Outcome::timeout;
  if (result != AVR_IOCTL_USB_OK) return Outcome::not_configured;
  auto& releases = released_[endpoint];
  report->bytes.assign(buffer.begin(), buffer.begin() + std::min<std::size_t>(size, kBankSize));
  report->read_at = board_.now();
  report->readable_at = releases.empty() ? board_.now() : releases.front();
  if (!releases.empty()) releases.pop_front();
  return Outcome::ok;
}

Outcome UsbHost::interrupt_write(std::uint8_t endpoint_address,
                                 const std::vector<std::uint8_t>& data, Cycles timeout) {
  const std::uint8_t endpoint = endpoint_address & 0x7F;
  if (endpoint == 0 || endpoint >= kModelEndpoints) return Outcome::not_configured;
  return wait_out(endpoint, data.data(), static_cast<std::uint32_t>(data.size()),
                  board_.now() + timeout);
}

std::uint8_t UsbHost::device_address() const {
  return board_.avr()->data[kUdaddr];
}

}  // namespace ballmouse::sim
