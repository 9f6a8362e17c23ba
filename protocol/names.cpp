#include "names.h"

namespace ballmouse {

const char* family_name(Family family) {
  switch (family) {
    case Family::spaceball:
      return "spaceball";
    case Family::magellan:
      return "magellan";
    case Family::spaceorb:
      return "spaceorb";
    case Family::unknown:
      break;
  }
  return "unknown";
}

const char* model_name(Model model) {
  switch (model) {
    case Model::sb1003:
      return "1003";
    case Model::sb2003:
      return "2003";
    case Model::sb2003b:
      return "2003B";
    case Model::sb2003c:
      return "2003C";
    case Model::sb3003:
      return "3003";
    case Model::sb3003c:
      return "3003C";
    case Model::sb4000flx:
      return "4000FLX";
    case Model::sb5000flxa:
      return "5000FLX-A";
    case Model::magellan:
      return "magellan";
    case Model::spaceball5000:
      return "spaceball5000";
    case Model::cadman:
      return "cadman";
    case Model::spaceorb360:
      return "spaceorb360";
    case Model::avenger:
      return "avenger";
    case Model::unknown:
      break;
  }
  return "unknown";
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
  switch (model) {
    case Model::sb1003:
    case Model::sb2003:
    case Model::sb2003b:
    case Model::sb2003c:
    case Model::sb3003:
    case Model::sb3003c:
    case Model::sb4000flx:
    case Model::sb5000flxa:
      return Family::spaceball;
    case Model::magellan:
    case Model::spaceball5000:
    case Model::cadman:
      return Family::magellan;
    case Model::spaceorb360:
    case Model::avenger:
      return Family::spaceorb;
    case Model::unknown:
      break;
  }
  return Family::unknown;
}

}  // namespace ballmouse
