#include "names.h"

#include "families.h"

namespace ballmouse {

const char* family_name(Family family) {
  const FamilyRow* row = family_row(family);
  return row ? row->name : "unknown";
}

const char* model_name(Model model) {
  const ModelRow* row = model_row(model);
  return row ? row->name : "unknown";
}

const char* error_name(ErrorCode error) {
  switch (error) {
    case ErrorCode::none:
      return "none";
    case ErrorCode::packet_too_long:
      return "packet too long";
    case ErrorCode::bad_length:
      return "wrong packet length";
    case ErrorCode::bad_escape:
      return "bad escape";
    case ErrorCode::bad_nibble:
      return "bad nibble character";
    case ErrorCode::bad_checksum:
      return "checksum mismatch";
    case ErrorCode::bad_xor:
      return "XOR check mismatch";
    case ErrorCode::device_error:
      return "device error";
    case ErrorCode::bad_command:
      return "device rejected a command";
    case ErrorCode::illegal_command:
      return "illegal command byte";
    case ErrorCode::framing_error:
      return "device framing error";
  }
  return "unknown error";
}

Family model_family(Model model) {
  const ModelRow* row = model_row(model);
  return row ? row->family : Family::unknown;
}

}  // namespace ballmouse
