// The (usage page, usage) entries hidapi 0.13's hidraw backend lists for one device: one per
// Collection item that has a Usage in scope, in descriptor order (docs/hid-devices.md §6.1: on
// Linux a 3Dconnexion device shows up as (1, 8), (0xFF00, 1), ... all with the same path; fixed
// only in 0.14). Reproducing that keeps the host's de-duplication honest.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

namespace ballmouse::hidsim {

struct UsagePair {
  std::uint16_t usage_page;
  std::uint16_t usage;
};

// HID 1.11 6.2.2: short items and long items; a Usage is local and every main item clears it.
// A descriptor without any such Collection gives one (0, 0) entry, as hidapi does.
std::vector<UsagePair> collection_usages(std::span<const std::uint8_t> report_descriptor);

}  // namespace ballmouse::hidsim
