// libFuzzer target: the USB/IP server's device side (tests/system/linux-usb) after an import,
// fed arbitrary bytes as the client's URB stream, against the real bridge firmware in simavr.
// Every answer is checked against what the client asked, framed here from the wire independently
// of usbip_wire.cpp: a RET_SUBMIT answers an outstanding CMD_SUBMIT of that seqnum, never with
// more bytes than its buffer_length, carries data only for IN and exactly actual_length of it;
// a RET_UNLINK is one header.
#include <stddef.h>
#include <stdint.h>

#include <algorithm>
#include <map>
#include <string>
#include <vector>

#include "tests/firmware/harness/simulated_bridge.h"
#include "tests/system/linux-usb/imported_bridge.h"
#include "tests/system/linux-usb/usbip_wire.h"

namespace {

using namespace ballmouse;
using namespace ballmouse::usbip;

void check(bool condition) {
  if (!condition) __builtin_trap();
}

uint32_t get32(const uint8_t* p) {
  return uint32_t{p[0]} << 24 | uint32_t{p[1]} << 16 | uint32_t{p[2]} << 8 | p[3];
}

struct Asked {
  uint32_t direction;
  int32_t buffer_length;
};

// The CMD_SUBMITs still waiting for their answer, by seqnum.
std::multimap<uint32_t, Asked> outstanding;

void check_answer(const std::vector<uint8_t>& reply) {
  check(reply.size() >= kUrbHeaderSize);
  const uint32_t command = get32(reply.data());
  if (command == kRetUnlink) {
    check(reply.size() == kUrbHeaderSize);
    return;
  }
  check(command == kRetSubmit);
  const auto asked = outstanding.find(get32(reply.data() + 4));
  check(asked != outstanding.end());
  const auto actual = static_cast<int32_t>(get32(reply.data() + 24));
  check(actual >= 0 && actual <= std::max(asked->second.buffer_length, 0));
  const size_t data = asked->second.direction == kDirectionIn ? static_cast<size_t>(actual) : 0;
  check(reply.size() == kUrbHeaderSize + data);
  outstanding.erase(asked);
}

// The bridge with a serial device attached, and the server's URB side on it.
struct Server {
  sim::SimulatedBridge bridge;
  ImportedBridge imported{bridge, check_answer, [](const std::string&) {}};

  Server() { bridge.connect_device("4000flx"); }
};

// Made once, and again should the firmware stop. Never destroyed: at exit the harness's board
// registry, a function-local static made after this one, is already gone.
Server& server() {
  static Server* current = nullptr;
  if (current == nullptr || current->bridge.board().stopped()) {
    delete current;
    current = new Server;
  }
  return *current;
}

// The CMD_SUBMITs in `bytes` as a client frames them; stops where the stream stops making sense.
void note_submits(const std::vector<uint8_t>& bytes) {
  size_t at = 0;
  while (bytes.size() - at >= kUrbHeaderSize) {
    const uint8_t* header = bytes.data() + at;
    const uint32_t command = get32(header);
    if (command == kCmdUnlink) {
      at += kUrbHeaderSize;
      continue;
    }
    if (command != kCmdSubmit) return;
    const uint32_t direction = get32(header + 12);
    const auto buffer_length = static_cast<int32_t>(get32(header + 24));
    const size_t out_data =
        direction == kDirectionOut && buffer_length > 0 ? static_cast<size_t>(buffer_length) : 0;
    if (bytes.size() - at - kUrbHeaderSize < out_data) return;
    outstanding.insert({get32(header + 4), {direction, buffer_length}});
    at += kUrbHeaderSize + out_data;
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  Server& current = server();
  std::string problem;
  check(current.imported.import("1-1", problem).has_value());
  outstanding.clear();
  std::vector<uint8_t> stream(data, data + size);
  note_submits(stream);
  current.imported.receive(stream);
  // Long enough for the interrupt IN URBs to be answered from the firmware's reports.
  current.bridge.run_for(sim::milliseconds(20));
  current.imported.release();
  return 0;
}
