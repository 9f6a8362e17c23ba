#include "virtual_host.h"

namespace ballmouse::emulator {

VirtualHost::VirtualHost(bool compressed) : compressed_(compressed) {}

std::string VirtualHost::exchange(std::string_view from_device, Micros now) {
  const auto now_ms = static_cast<std::uint32_t>(now / kMillisecond);
  if (!probing_ && family_ == Family::unknown && now_ms >= retry_at_ms_) {
    prober_.start(now_ms);
    probing_ = true;
  }

  for (const char character : from_device) {
    const auto byte = static_cast<std::uint8_t>(character);
    if (probing_) prober_.on_byte(byte, now_ms);
    EventBuffer decoded;
    decoder_.feed(byte, decoded);
    for (std::uint8_t i = 0; i < decoded.count; ++i) {
      Event event = decoded.events[i];
      event.text = nullptr;
      event.text_length = 0;
      events_.push_back(event);
      if (family_ != Family::unknown) initializer_.on_event(event, now_ms);
    }
  }

  std::string to_device;
  while (probing_) {
    const ProbeStep step = prober_.next(now_ms);
    if (step.kind == ProbeStep::Kind::wait) break;
    if (step.kind == ProbeStep::Kind::send) {
      to_device.append(reinterpret_cast<const char*>(step.bytes), step.length);
    } else if (step.kind == ProbeStep::Kind::found) {
      probing_ = false;
      family_ = step.family;
      initializer_.start(family_, compressed_, family_row(family_)->probe_ends_in_banner, now_ms);
    } else if (step.kind == ProbeStep::Kind::not_found) {
      probing_ = false;
      retry_at_ms_ = now_ms + Prober::retry_delay_ms(failed_rounds_);
      if (failed_rounds_ < 255) ++failed_rounds_;
    }
  }

  if (family_ != Family::unknown) {
    std::uint8_t command[32];
    const std::size_t length = initializer_.next(now_ms, command, sizeof command);
    to_device.append(reinterpret_cast<const char*>(command), length);
  }
  return to_device;
}

}  // namespace ballmouse::emulator
