// Host-to-device commands of the SpaceOrb 360 / SpaceBall Avenger (docs/protocols.md §3.6, §9):
// a header byte with bit 7 clear, data bytes with bit 7 set, then CR.
//
// Each function writes one complete command, CR included, into `out` and returns its length, or
// 0 when `capacity` is too small or an argument does not fit its field.
//
// There is no beep command: the SpaceOrb has no beeper (3.6). Nor is there a reset command or
// a way to read the period back.
#pragma once

#include <stddef.h>
#include <stdint.h>

namespace ballmouse {

// Command headers (3.6).
constexpr uint8_t kSpaceOrbInfoQuery = '?';
constexpr uint8_t kSpaceOrbPeriodCommand = 'P';
constexpr uint8_t kSpaceOrbBallRequest = 'd';
constexpr uint8_t kSpaceOrbNullRegionQuery = 'n';
constexpr uint8_t kSpaceOrbNullRegionCommand = 'N';

// 3.6: the pulse period is 11 bits of milliseconds; 33 ms (about 30 Hz) after power-up.
constexpr uint16_t kSpaceOrbDefaultPeriodMs = 33;
constexpr uint16_t kSpaceOrbMaxPeriodMs = 0x7FF;
// 3.6: the null region is 7 bits.
constexpr uint8_t kSpaceOrbMaxNullRegion = 0x7F;

// `P` `1000 pppp` `1ppp pppp`: the ball is sampled every `period_ms` (0 stops sensing).
// Returns 0 for a period above kSpaceOrbMaxPeriodMs.
size_t spaceorb_encode_period(uint16_t period_ms, uint8_t* out, size_t capacity);

// `N` `1vvv vvvv`: sets the null region. Returns 0 for a value above kSpaceOrbMaxNullRegion.
size_t spaceorb_encode_null_region(uint8_t value, uint8_t* out, size_t capacity);

// `n`: asks for the null region, answered with an `N` packet.
size_t spaceorb_encode_null_region_query(uint8_t* out, size_t capacity);

// `d`: asks for a `D` packet now; at rest the answer is one more all-zero packet.
size_t spaceorb_encode_ball_request(uint8_t* out, size_t capacity);

// `?`: asks for the information lines `!1` (model and firmware) and `!2`.
size_t spaceorb_encode_info_query(uint8_t* out, size_t capacity);

// Command `index` of what the project sends once a SpaceOrb has been detected; 0 past the end.
// The device needs no set-up to send data (3.1), so this only identifies it and restores the
// period: index 0 `?` (the model and firmware, also when the power-up `R` banner was missed),
// index 1 `P` 33 ms (the default, in case an earlier program stopped sensing with `P` 0, which
// cannot be read back).
size_t spaceorb_init_command(uint8_t index, uint8_t* out, size_t capacity);

}  // namespace ballmouse
