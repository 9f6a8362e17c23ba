// What the emulated user does, over time: a script read from JSON lines, or the built-in
// generator. One line per step, applied at its time "t" (seconds from the emulator's start):
//
//   {"t":1.5,"raw":[100,-200,300,40,-50,60],"buttons":1}   wire order, device units
//   {"t":2.0,"axes":[100,-200,300,40,-50,60]}              canonical frame (section 5)
//   {"t":3.0,"buttons":0}                                  axes stay as they were
//   {"t":4.0,"event":"self-reset"}      also "power-off" and "power-on"
//
// "buttons" uses the decoder's mask numbering for the family (docs/protocols.md §6).
#pragma once

#include <istream>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "device.h"

namespace ballmouse::emulator {

enum class ScriptAction { none, power_on, power_off, self_reset };

struct ScriptStep {
  Micros at = 0;
  std::optional<std::array<std::int16_t, kAxisCount>> raw;
  std::optional<std::uint16_t> buttons;
  ScriptAction action = ScriptAction::none;
};

struct ScriptError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// Throws ScriptError whose text starts with where the fault is, "LINE: " or, for a line that is no
// JSON, "LINE:COL: ". Steps come out sorted by time.
std::vector<ScriptStep> parse_script(std::istream& input, Family family);

// The generator: a repeating tour that pushes each axis both ways in turn, then twists two axes
// at once, then presses buttons 1 and 2, with rests in between, scaled to the family's usual
// range. Any kGeneratedTourLength of it holds every part once.
constexpr Micros kGeneratedTourLength = 16 * kSecond;
PhysicalState generated_state(Family family, Micros now);

// Applies a script (or the generator, when the script is empty) to a device as time passes.
class Player {
 public:
  Player(Device& device, std::vector<ScriptStep> script);

  void advance(Micros now);
  bool scripted() const { return !script_.empty(); }
  // The time of the last step; 0 with the generator, which never ends.
  Micros end() const;
  bool finished(Micros now) const;

 private:
  Device& device_;
  std::vector<ScriptStep> script_;
  std::size_t next_ = 0;
  PhysicalState state_;
};

}  // namespace ballmouse::emulator
