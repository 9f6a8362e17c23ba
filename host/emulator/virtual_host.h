// A host in simulated time that finds, identifies and initialises a device exactly as the bridge
// and the host serial source do: protocol/prober.h, then protocol/initializer.h, with every
// byte also going through the auto-detecting decoder.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "device.h"
#include "protocol/auto_decoder.h"
#include "protocol/initializer.h"
#include "protocol/prober.h"

namespace ballmouse::emulator {

class VirtualHost {
 public:
  // `compressed` asks a Magellan for the compressed data format.
  explicit VirtualHost(bool compressed = false);

  // The device sent `from_device` up to `now`; returns what the host sends back now.
  std::string exchange(std::string_view from_device, Micros now);

  Family family() const { return family_; }
  bool initialised() const { return family_ != Family::unknown && initializer_.initialised(); }
  // Every decoded event so far (text pointers cleared: they would dangle).
  const std::vector<Event>& events() const { return events_; }

 private:
  bool compressed_;
  Prober prober_;
  Initializer initializer_;
  AutoDecoder decoder_;
  Family family_ = Family::unknown;
  std::uint8_t failed_rounds_ = 0;
  std::uint32_t retry_at_ms_ = 0;
  bool probing_ = false;
  std::vector<Event> events_;
};

}  // namespace ballmouse::emulator
