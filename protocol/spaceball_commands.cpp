#include "spaceball_commands.h"

namespace ballmouse {

namespace {

constexpr uint16_t kMaxPulseMs = 0x0FFF;  // 1.6: 12 bits
constexpr uint8_t kMaxSixBitValue = 0x3F;

bool is_4000_class(Model model) {
  return model == Model::sb4000flx || model == Model::sb5000flxa;
}

// Copies `length` bytes of `text` and a CR; 0 if they do not fit.
size_t write_command(const char* text, size_t length, uint8_t* out, size_t capacity) {
  if (length + 1 > capacity) return 0;
  for (size_t i = 0; i < length; ++i)
    out[i] = static_cast<uint8_t>(text[i]);
  out[length] = kSpaceballCr;
  return length + 1;
}

size_t write_command(const char* text, uint8_t* out, size_t capacity) {
  size_t length = 0;
  while (text[length])
    ++length;
  return write_command(text, length, out, capacity);
}

// A header followed by a NUL-terminated argument, within the ball's 15-character input limit.
size_t write_with_argument(char header, const char* argument, uint8_t* out, size_t capacity) {
  char command[kSpaceballMaxCommandLength];
  command[0] = header;
  size_t length = 1;
  for (; argument[length - 1]; ++length) {
    if (length == kSpaceballMaxCommandLength) return 0;
    command[length] = argument[length - 1];
  }
  return write_command(command, length, out, capacity);
}

bool is_beep_character(char c) {
  return (c >= 'a' && c <= 'o') || (c >= 'A' && c <= 'O') || c == '@' || c == '`';
}

// The init lists of 1.6, after the reset step.
const char* const kAlpha3Init[] = {"CB", "P@r@r", "MSSV", "Z", "hm", "k"};
const char* const kFlxInit[] = {"\"", "YS", "M", "k"};

}  // namespace

size_t spaceball_encode_reset(Model model, uint8_t* out, size_t capacity) {
  return write_command(is_4000_class(model) ? "@" : "@RESET", out, capacity);
}

size_t spaceball_encode_probe_reset(uint8_t* out, size_t capacity) {
  return write_command("\r@RESET", out, capacity);
}

size_t spaceball_encode_beep(const char* sequence, uint8_t* out, size_t capacity) {
  for (const char* c = sequence; *c; ++c) {
    if (!is_beep_character(*c)) return 0;
  }
  return write_with_argument('B', sequence, out, capacity);
}

size_t spaceball_encode_single_beep(uint8_t* out, size_t capacity) {
  return write_command("S", out, capacity);
}

size_t spaceball_encode_rezero(uint8_t* out, size_t capacity) {
  return write_command("Z", out, capacity);
}

// 1.6: value = (c1 & 3F) * 64 + (c2 & 3F), high character first.
size_t spaceball_encode_pulse(uint16_t max_ms, uint16_t min_ms, uint8_t* out, size_t capacity) {
  if (max_ms > kMaxPulseMs || min_ms > kMaxPulseMs) return 0;
  const char command[] = {
      'P',
      static_cast<char>(spaceball_six_bit_char(static_cast<uint8_t>(max_ms >> 6))),
      static_cast<char>(spaceball_six_bit_char(static_cast<uint8_t>(max_ms))),
      static_cast<char>(spaceball_six_bit_char(static_cast<uint8_t>(min_ms >> 6))),
      static_cast<char>(spaceball_six_bit_char(static_cast<uint8_t>(min_ms))),
  };
  return write_command(command, sizeof command, out, capacity);
}

size_t spaceball_encode_null_region(uint8_t region, uint8_t* out, size_t capacity) {
  if (region > kMaxSixBitValue) return 0;
  const char command[] = {'N', static_cast<char>(spaceball_six_bit_char(region)), '!'};
  return write_command(command, sizeof command, out, capacity);
}

size_t spaceball_encode_feel(SpaceballFeelAxes axes, uint8_t curve, uint8_t* out, size_t capacity) {
  if (curve > kMaxSixBitValue) return 0;
  const char which = axes == SpaceballFeelAxes::translation ? 'T'
                     : axes == SpaceballFeelAxes::rotation  ? 'R'
                                                            : 'B';
  const char command[] = {'F', which, static_cast<char>(spaceball_six_bit_char(curve))};
  return write_command(command, sizeof command, out, capacity);
}

size_t spaceball_encode_sensitivity(SpaceballSensitivity sensitivity, uint8_t* out,
                                    size_t capacity) {
  return write_command(sensitivity == SpaceballSensitivity::cubic ? "YC" : "YS", out, capacity);
}

size_t spaceball_encode_ball_mode(Model model, bool enable, uint8_t* out, size_t capacity) {
  if (is_4000_class(model)) return write_command(enable ? "M" : "-", out, capacity);
  return enable ? write_command("MSSV", out, capacity) : 0;
}

size_t spaceball_encode_communications_mode(SpaceballCommMode mode, uint8_t* out, size_t capacity) {
  switch (mode) {
    case SpaceballCommMode::binary:
      return write_command("CB", out, capacity);
    case SpaceballCommMode::binary_crlf:
      return write_command("Cb", out, capacity);
    case SpaceballCommMode::printable:
      return write_command("CP", out, capacity);
    case SpaceballCommMode::printable_crlf:
      return write_command("Cp", out, capacity);
  }
  return 0;
}

size_t spaceball_encode_request_buttons(uint8_t* out, size_t capacity) {
  return write_command("k", out, capacity);
}

size_t spaceball_encode_request_motion(uint8_t* out, size_t capacity) {
  return write_command("d", out, capacity);
}

size_t spaceball_encode_request_model(uint8_t* out, size_t capacity) {
  return write_command("hm", out, capacity);
}

size_t spaceball_encode_request_help(uint8_t* out, size_t capacity) {
  return write_command("h", out, capacity);
}

size_t spaceball_encode_request_version(uint8_t* out, size_t capacity) {
  return write_command("hv", out, capacity);
}

size_t spaceball_encode_request_descriptor(uint8_t* out, size_t capacity) {
  return write_command("\"", out, capacity);
}

size_t spaceball_encode_request_null_region(uint8_t* out, size_t capacity) {
  return write_command("n", out, capacity);
}

size_t spaceball_encode_request_zero_data(uint8_t* out, size_t capacity) {
  return write_command("z", out, capacity);
}

size_t spaceball_encode_echo(const char* text, uint8_t* out, size_t capacity) {
  for (const char* c = text; *c; ++c) {
    if (*c == '\r' || *c == kSpaceballXon || *c == kSpaceballXoff) return 0;
  }
  return write_with_argument('%', text, out, capacity);
}

size_t spaceball_init_command(Model model, uint8_t index, uint8_t* out, size_t capacity) {
  if (is_4000_class(model)) {
    if (index >= sizeof kFlxInit / sizeof kFlxInit[0]) return 0;
    return write_command(kFlxInit[index], out, capacity);
  }
  if (index >= sizeof kAlpha3Init / sizeof kAlpha3Init[0]) return 0;
  return write_command(kAlpha3Init[index], out, capacity);
}

}  // namespace ballmouse
