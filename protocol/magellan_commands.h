// Host-to-device commands of the Magellan family (docs/protocols.md §2.3, §2.7, §8.4, §9).
//
// Every command has a fixed number of characters and its arguments are nibble characters (2.2).
// Each function writes one complete command, CR included, into out and returns its byte count, or
// 0 when capacity is too small. Nibble arguments use their low 4 bits.
#pragma once

#include <stddef.h>
#include <stdint.h>

namespace ballmouse {

// The third nibble of `l` (Plus XT LEDs, 2.3).
constexpr uint8_t kMagellanLedLeftYellow = 1 << 0;
constexpr uint8_t kMagellanLedRightYellow = 1 << 1;
constexpr uint8_t kMagellanLedRed = 1 << 2;

// `m<n>`: mode bits kMagellanMode* (m3 = translation + rotation).
size_t magellan_encode_mode(uint8_t mode, uint8_t* out, size_t capacity);
// `c<n1><n2>`: mode bits kMagellanMode*, option bits kMagellanOption*.
size_t magellan_encode_config(uint8_t mode, uint8_t options, uint8_t* out, size_t capacity);
// `p<max><min>`: period codes, each selecting (code + 1) * 20 ms.
size_t magellan_encode_period(uint8_t max_code, uint8_t min_code, uint8_t* out, size_t capacity);
// `q<t><r>`: sensitivity, 0 linear, 1-15 ballistic.
size_t magellan_encode_sensitivity(uint8_t translation, uint8_t rotation, uint8_t* out,
                                   size_t capacity);
// `n<r>`: null radius 0-15.
size_t magellan_encode_null_radius(uint8_t radius, uint8_t* out, size_t capacity);
// `z`: the current cap position becomes the rest position.
size_t magellan_encode_rezero(uint8_t* out, size_t capacity);
// `b<n>`: duration_index 0-7 selects 32, 64, 125, 250, 500, 1000, 1500, 2000 ms.
size_t magellan_encode_beep(bool on, uint8_t duration_index, uint8_t* out, size_t capacity);
// `f<n>`: all LEDs (true) or the run-light, duration_index as for the beep.
size_t magellan_encode_flasher(bool all_leds, uint8_t duration_index, uint8_t* out,
                               size_t capacity);
// `l<n1><n2><n3>`: LED bits kMagellanLed*; the two other nibbles are reserved and sent as 0.
size_t magellan_encode_leds(uint8_t leds, uint8_t* out, size_t capacity);

// Queries: `mQ`, `cQ`, `pQ`, `qQ`, `nQ`, `lQ`, `kQ`, `vQ`, `dQ`.
size_t magellan_encode_mode_query(uint8_t* out, size_t capacity);
size_t magellan_encode_config_query(uint8_t* out, size_t capacity);
size_t magellan_encode_period_query(uint8_t* out, size_t capacity);
size_t magellan_encode_sensitivity_query(uint8_t* out, size_t capacity);
size_t magellan_encode_null_radius_query(uint8_t* out, size_t capacity);
size_t magellan_encode_leds_query(uint8_t* out, size_t capacity);
size_t magellan_encode_key_query(uint8_t* out, size_t capacity);
size_t magellan_encode_version_query(uint8_t* out, size_t capacity);
size_t magellan_encode_data_query(uint8_t* out, size_t capacity);

// Step `index` of the recommended project init (2.7): `\r`, `vQ`, `m3`, `c3B` (extkey on; `c33`
// with compress too when compressed), `pAA`, `nH`, `z`, `kQ`. Returns 0 past the last step. The
// host waits for each echo before the next step.
size_t magellan_init_command(bool compressed, uint8_t index, uint8_t* out, size_t capacity);

// `\rvQ\r`: the probe of 8.4 step 2 (the CR first clears a half-sent command).
size_t magellan_encode_probe(uint8_t* out, size_t capacity);

}  // namespace ballmouse
