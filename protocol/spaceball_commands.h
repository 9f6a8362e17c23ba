// Host-to-ball commands of docs/protocols.md §1.6 and §9. Each function writes one complete
// command, CR included, into the caller's buffer and returns its length, or 0 when the buffer is
// too small or the arguments cannot be sent (each says which).
#pragma once

#include <stddef.h>
#include <stdint.h>

#include "event.h"
#include "spaceball_wire.h"

namespace ballmouse {

// `@RESET` (1003–3003, and a ball not yet identified) or `@` (4000 FLX, 5000FLX-A).
size_t spaceball_encode_reset(Model model, uint8_t* out, size_t capacity);
// `\r@RESET\r`, what the prober sends (8.4): the leading CR ends any half-received command.
size_t spaceball_encode_probe_reset(uint8_t* out, size_t capacity);

// `B<sequence>`: a–o a tone, A–O a pause, `@` clears the queue, `` ` `` asks for a `B` when it
// is played. Empty asks for the rest of the queue. 0 for other characters, or for more than 14
// (the ball takes 15 characters before the CR: 1.1).
size_t spaceball_encode_beep(const char* sequence, uint8_t* out, size_t capacity);
// `S`: the 4000's single beep.
size_t spaceball_encode_single_beep(uint8_t* out, size_t capacity);

// `Z`: the current force becomes the rest position.
size_t spaceball_encode_rezero(uint8_t* out, size_t capacity);

// `P<MM><mm>`: the longest and shortest time between `D` packets, in ms, 0–4095 each
// (12 bits as two 6-bit characters); 0 for larger values. 50/50 is `P@r@r`.
size_t spaceball_encode_pulse(uint16_t max_ms, uint16_t min_ms, uint8_t* out, size_t capacity);

// `N<nr>!`: the null region, 0–63, in the three characters alpha-3 needs (1.6). The pad
// character is the `!` with which the ball answers `n`.
size_t spaceball_encode_null_region(uint8_t region, uint8_t* out, size_t capacity);

// `FT<c>`, `FR<c>`, `FB<c>`: the response curve, 0x00 linear, 0x01–0x38 a power curve, 0x39–0x3F
// cubic (0–63; 0 for larger values).
enum class SpaceballFeelAxes : uint8_t { translation, rotation, both };
constexpr uint8_t kSpaceballFeelLinear = 0x00;
constexpr uint8_t kSpaceballFeelDefault = 0x30;  // power 2.45
constexpr uint8_t kSpaceballFeelCubic = 0x3F;
size_t spaceball_encode_feel(SpaceballFeelAxes axes, uint8_t curve, uint8_t* out, size_t capacity);

// `YS` / `YC`: the 4000's standard or cubic sensitivity.
enum class SpaceballSensitivity : uint8_t { standard, cubic };
size_t spaceball_encode_sensitivity(SpaceballSensitivity sensitivity, uint8_t* out,
                                    size_t capacity);

// Motion data on or off: `MSSV` on a 1003–3003 (or a ball not yet identified), bare `M` and `-`
// on a 4000/5000. The older balls have no documented "off": 0 for enable = false there.
size_t spaceball_encode_ball_mode(Model model, bool enable, uint8_t* out, size_t capacity);

// `CB`, `Cb`, `CP`, `Cp`.
size_t spaceball_encode_communications_mode(SpaceballCommMode mode, uint8_t* out, size_t capacity);

// Requests: `k` buttons, `d` one `D` packet, `hm` the model, `h` help (the 4000's version),
// `hv` the alpha-3 version, `"` the 4000 descriptor, `n` the null region, `z` the zero data.
size_t spaceball_encode_request_buttons(uint8_t* out, size_t capacity);
size_t spaceball_encode_request_motion(uint8_t* out, size_t capacity);
size_t spaceball_encode_request_model(uint8_t* out, size_t capacity);
size_t spaceball_encode_request_help(uint8_t* out, size_t capacity);
size_t spaceball_encode_request_version(uint8_t* out, size_t capacity);
size_t spaceball_encode_request_descriptor(uint8_t* out, size_t capacity);
size_t spaceball_encode_request_null_region(uint8_t* out, size_t capacity);
size_t spaceball_encode_request_zero_data(uint8_t* out, size_t capacity);

// `%<text>`, echoed by the ball. 0 if the text holds CR, XON or XOFF, or more than 14 characters.
size_t spaceball_encode_echo(const char* text, uint8_t* out, size_t capacity);

// Command `index` of the recommended init after the reset step (1.6): 1003–3003 and unknown
// `CB`, `P@r@r`, `MSSV`, `Z`, `hm`, `k`; 4000/5000 `"`, `YS`, `M`, `k`. 0 past the end.
size_t spaceball_init_command(Model model, uint8_t index, uint8_t* out, size_t capacity);

}  // namespace ballmouse
