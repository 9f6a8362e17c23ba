#include "serial_peer.h"

#include <algorithm>

extern "C" {
#include <avr_uart.h>
}

namespace ballmouse::sim {

namespace {

// USART1 registers (ATmega32U4 datasheet 18.11), data-space addresses.
constexpr std::uint16_t kUcsr1a = 0xC8;
constexpr std::uint16_t kUcsr1b = 0xC9;
constexpr std::uint16_t kUcsr1c = 0xCA;
constexpr std::uint16_t kUbrr1l = 0xCC;
constexpr std::uint16_t kUbrr1h = 0xCD;
constexpr std::uint8_t kU2x1 = 1 << 1;
constexpr std::uint8_t kRxen1 = 1 << 4;
constexpr std::uint8_t kUsbs1 = 1 << 3;

// How often the device's own clock is advanced while the line is idle.
constexpr Cycles kServicePeriod = milliseconds(1);
// docs/testing.md §5.3.3: the model always counts a parity bit.
constexpr Cycles kModelBitsPerFrame = 11;

bool line_powered(const emulator::Device& device) {
  return device.line_settings() == emulator::LineSettings::spaceorb_8n1_dtr_rts;
}

bool hardware_flow_controlled(const emulator::Device& device) {
  return device.line_settings() == emulator::LineSettings::magellan_8n2_rtscts;
}

}  // namespace

SerialPeer::SerialPeer(Board& board, ControlLines lines) : board_(board), lines_(lines) {
  avr_t* avr = board_.avr();
  avr_irq_register_notify(
      avr_io_getirq(avr, AVR_IOCTL_UART_GETIRQ('1'), UART_IRQ_OUTPUT),
      [](avr_irq_t*, std::uint32_t value, void* param) {
        static_cast<SerialPeer*>(param)->on_bridge_byte(static_cast<std::uint8_t>(value));
      },
      this);
  avr_irq_register_notify(
      avr_io_getirq(avr, AVR_IOCTL_UART_GETIRQ('1'), UART_IRQ_OUT_XOFF),
      [](avr_irq_t*, std::uint32_t, void* param) {
        static_cast<SerialPeer*>(param)->model_fifo_full_ = true;
      },
      this);
  avr_irq_register_notify(
      avr_io_getirq(avr, AVR_IOCTL_UART_GETIRQ('1'), UART_IRQ_OUT_XON),
      [](avr_irq_t*, std::uint32_t, void* param) {
        auto* peer = static_cast<SerialPeer*>(param);
        peer->model_fifo_full_ = false;
        peer->schedule_service(peer->board_.now());
      },
      this);
  // The device's RTS: ready to receive unless a test says otherwise (the emulators model no RTS
  // of their own).
  drive_device_rts();
  board_.on_reset([this] {
    drive_device_rts();
    model_fifo_full_ = false;
  });
  schedule_service(board_.now());
}

void SerialPeer::set_device_rts(bool asserted) {
  device_rts_ = asserted;
  drive_device_rts();
}

void SerialPeer::drive_device_rts() {
  if (lines_.cts) {
    board_.drive_pin(lines_.cts->port, lines_.cts->bit, device_rts_ != lines_.active_low);
  }
}

void SerialPeer::plug(std::unique_ptr<emulator::Device> device) {
  if (device_ && powered_) device_->power_off(device_time());
  device_ = std::move(device);
  script_.clear();
  next_step_ = 0;
  state_ = {};
  plugged_ = device_ != nullptr;
  switched_on_ = false;
  powered_ = false;
  drop_device_bytes();
}

void SerialPeer::unplug() {
  if (device_ && powered_) device_->power_off(device_time());
  plugged_ = false;
  powered_ = false;
  drop_device_bytes();
}

// What the old device had not yet put on the wire goes with it.
void SerialPeer::drop_device_bytes() {
  waiting_.erase(std::remove_if(waiting_.begin(), waiting_.end(),
                                [](const LineByte& b) { return b.from_device; }),
                 waiting_.end());
}

void SerialPeer::power_on() {
  switched_on_ = true;
  follow_power_lines();
}

void SerialPeer::power_off() {
  switched_on_ = false;
  follow_power_lines();
}

void SerialPeer::follow_power_lines() {
  bool supply = plugged_ && switched_on_;
  if (supply && device_ && line_powered(*device_) && lines_.dtr && lines_.rts) {
    supply = dtr_asserted() && rts_asserted();
  }
  if (!device_ || supply == powered_) return;
  powered_ = supply;
  if (powered_) {
    device_->power_on(device_time());
  } else {
    device_->power_off(device_time());
  }
}

void SerialPeer::play(std::vector<emulator::ScriptStep> script) {
  const emulator::Micros start = device_time();
  for (auto& step : script)
    step.at += start;
  script_ = std::move(script);
  next_step_ = 0;
  schedule_service(board_.now());
}

void SerialPeer::set_state(const emulator::PhysicalState& state) {
  state_ = state;
  if (device_ && plugged_) device_->set_state(state_, device_time());
  schedule_service(board_.now());
}

void SerialPeer::play_due_steps() {
  const emulator::Micros now = device_time();
  for (; next_step_ < script_.size() && script_[next_step_].at <= now; ++next_step_) {
    const emulator::ScriptStep& step = script_[next_step_];
    switch (step.action) {
      case emulator::ScriptAction::power_on:
        power_on();
        break;
      case emulator::ScriptAction::power_off:
        power_off();
        break;
      case emulator::ScriptAction::self_reset:
        if (device_ && powered_) device_->self_reset(now);
        break;
      case emulator::ScriptAction::none:
        break;
    }
    if (step.raw) state_.raw = *step.raw;
    if (step.buttons) state_.buttons = *step.buttons;
    if ((step.raw || step.buttons) && device_ && plugged_) device_->set_state(state_, now);
  }
}

void SerialPeer::send_noise(std::string_view bytes) {
  for (const char byte : bytes)
    waiting_.push_back({static_cast<std::uint8_t>(byte), false});
  schedule_service(board_.now());
}

void SerialPeer::send_break(Cycles duration) {
  const Cycles start = std::max(board_.now(), line_free_at_);
  break_until_ = start + frame_cycles() + duration;
  board_.at(start, [this] { inject({0x00, false}); });
  schedule_service(break_until_);
}

const avr_uart_t* SerialPeer::uart() const {
  for (const avr_io_t* io = board_.avr()->io_port; io; io = io->next) {
    const auto* port = reinterpret_cast<const avr_uart_t*>(io);
    if (std::string_view(io->kind) == "uart" && port->name == '1') return port;
  }
  return nullptr;
}

Cycles SerialPeer::frame_cycles() const {
  const avr_uart_t* port = uart();
  if (port && port->cycles_per_byte > 0) return port->cycles_per_byte;
  const std::uint8_t* data = board_.avr()->data;
  const Cycles divisor = (data[kUcsr1a] & kU2x1) ? 8 : 16;
  const Cycles ubrr = ((data[kUbrr1h] & 0x0F) << 8) | data[kUbrr1l];
  return kModelBitsPerFrame * divisor * (ubrr + 1);
}

unsigned SerialPeer::baud() const {
  if (!receiver_enabled()) return 0;
  const std::uint8_t* data = board_.avr()->data;
  const unsigned divisor = (data[kUcsr1a] & kU2x1) ? 8 : 16;
  const unsigned ubrr = ((data[kUbrr1h] & 0x0F) << 8) | data[kUbrr1l];
  return kCpuFrequency / (divisor * (ubrr + 1));
}

bool SerialPeer::two_stop_bits() const {
  return board_.avr()->data[kUcsr1c] & kUsbs1;
}

bool SerialPeer::receiver_enabled() const {
  return board_.avr()->data[kUcsr1b] & kRxen1;
}

bool SerialPeer::line_asserted(const std::optional<Pin>& pin) const {
  if (!pin || !board_.pin_is_output(pin->port, pin->bit)) return false;
  return board_.pin_output_level(pin->port, pin->bit) != lines_.active_low;
}

bool SerialPeer::dtr_asserted() const {
  return line_asserted(lines_.dtr);
}
bool SerialPeer::rts_asserted() const {
  return line_asserted(lines_.rts);
}

emulator::Micros SerialPeer::device_time() const {
  return static_cast<emulator::Micros>(board_.now() / kCyclesPerMicrosecond);
}

std::string SerialPeer::sent_text(Cycles since) const {
  std::string text;
  for (const TimedByte& sent : sent_by_bridge_) {
    if (sent.at >= since) text += static_cast<char>(sent.byte);
  }
  return text;
}

void SerialPeer::schedule_service(Cycles at) {
  at = std::max(at, board_.now());
  if (service_at_ != 0 && service_at_ <= at) return;
  service_at_ = at;
  board_.at(at, [this, at] {
    if (service_at_ == at) service();
  });
}

void SerialPeer::service() {
  service_at_ = 0;
  follow_power_lines();
  play_due_steps();
  if (device_ && plugged_) {
    device_->advance(device_time());
    take_device_output();
  }
  inject_next();
  Cycles next = board_.now() + kServicePeriod;
  if (!waiting_.empty() && !model_fifo_full_) {
    next = std::min(next, std::max({line_free_at_, break_until_, board_.now() + 1}));
  }
  schedule_service(next);
}

void SerialPeer::take_device_output() {
  const std::string bytes = device_->take_output();
  // A break holds the line: the device's bytes go nowhere.
  if (!powered_ || board_.now() < break_until_) return;
  for (const char byte : bytes)
    waiting_.push_back({static_cast<std::uint8_t>(byte), true});
}

void SerialPeer::inject_next() {
  const Cycles now = board_.now();
  if (waiting_.empty() || model_fifo_full_ || now < line_free_at_) return;
  if (now < break_until_) return;
  const LineByte next = waiting_.front();
  // The Magellan holds its output while the bridge keeps RTS (its CTS) de-asserted.
  if (next.from_device && device_ && hardware_flow_controlled(*device_) && lines_.rts &&
      !rts_asserted()) {
    return;
  }
  waiting_.pop_front();
  inject(next);
}

void SerialPeer::inject(const LineByte& byte) {
  const Cycles frame = frame_cycles();
  line_free_at_ = board_.now() + frame;
  // With the receiver off the byte is on the wire but nobody hears it.
  if (!receiver_enabled()) return;
  avr_raise_irq(avr_io_getirq(board_.avr(), AVR_IOCTL_UART_GETIRQ('1'), UART_IRQ_INPUT), byte.byte);
  // docs/testing.md §5.3.2: RXC (the stop bit) one model frame after the start bit.
  if (byte.from_device) {
    device_output_ += static_cast<char>(byte.byte);
    device_output_times_.push_back(board_.now() + frame);
  }
}

void SerialPeer::on_bridge_byte(std::uint8_t byte) {
  sent_by_bridge_.push_back({byte, board_.now()});
  // docs/testing.md §5.3.2: the byte is reported at the UDR1 write, a frame before it is on the
  // wire; the device hears it once its stop bit has gone out.
  board_.at(board_.now() + frame_cycles(), [this, byte] {
    if (!device_ || !plugged_ || !powered_) return;
    device_->receive(byte, device_time());
    take_device_output();
    schedule_service(board_.now());
  });
}

}  // namespace ballmouse::sim
