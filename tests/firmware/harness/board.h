// The bridge's ATmega32U4 inside simavr: the real firmware ELF loaded and run with the settings
// of docs/testing.md §5.2 and §5.5 (no wall-clock sleeping, no UART console), simulated time
// counted in CPU cycles, and the hooks the serial and USB sides of the harness hang on.
//
// Everything runs on the calling thread (docs/testing.md §5.6.12): the harness acts between two
// instructions, either from the test's own code or from actions scheduled at exact cycles.
#pragma once

#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <string>
#include <vector>

extern "C" {
#include <avr_ioport.h>
#include <sim_avr.h>
}

namespace ballmouse::sim {

using Cycles = std::uint64_t;

// The bridge boards run at 16 MHz (docs/testing.md §5.2): 16 000 cycles are 1 ms.
constexpr std::uint32_t kCpuFrequency = 16'000'000;
constexpr Cycles kCyclesPerMicrosecond = kCpuFrequency / 1'000'000;
constexpr Cycles kCyclesPerMillisecond = kCpuFrequency / 1'000;

constexpr Cycles milliseconds(std::uint64_t ms) {
  return ms * kCyclesPerMillisecond;
}
constexpr double to_microseconds(Cycles cycles) {
  return static_cast<double>(cycles) / kCyclesPerMicrosecond;
}

// Where the firmware under test is, as the build put it (BALLMOUSE_BRIDGE_ELF); the
// environment variable of the same name overrides it.
std::string bridge_elf_path();

class Board {
 public:
  using Action = std::function<void()>;
  // A firmware write to an I/O register: the value written, and the register as the firmware
  // reads it just before and just after the write (the model's handlers can change both).
  struct RegisterWrite {
    std::uint8_t value;
    std::uint8_t before;
    std::uint8_t after;
  };
  using WriteObserver = std::function<void(const RegisterWrite& write)>;

  // Loads the ELF and powers the chip up. Throws std::runtime_error when the file is missing or
  // is not an AVR ELF.
  explicit Board(const std::string& elf_path);
  ~Board();
  Board(const Board&) = delete;
  Board& operator=(const Board&) = delete;

  avr_t* avr() { return avr_; }
  Cycles now() const { return avr_->cycle; }

  // Runs the firmware until `cycle`, or until the core stops (crash, `cli; sleep`). Returns
  // false if it stopped.
  bool run_until(Cycles cycle);
  bool run_for(Cycles cycles) { return run_until(now() + cycles); }
  // Runs until done() holds, checked after every instruction, or until `deadline`. Returns
  // whether done() became true.
  bool run_until(const std::function<bool()>& done, Cycles deadline);
  // One instruction, or one jump over a stretch of sleep. False once the core has stopped.
  bool step();
  bool stopped() const;
  // "crashed at PC 0x...", or empty while the core runs.
  std::string stop_reason() const;

  // Runs `action` between two instructions once the cycle counter reaches `cycle` (at once, on
  // the next step, if it already has). Scheduled actions survive resets of the chip.
  void at(Cycles cycle, Action action);
  // Runs `action` every `period` cycles from now + period, for as long as it returns true.
  void every(Cycles period, std::function<bool()> action);

  // A reset as on the RESET pin after a power cycle: the firmware starts again, EEPROM and
  // flash keep their content, SRAM is filled with a pattern (it would hold noise on silicon).
  // Only from the test's own code, never from a scheduled action.
  void power_cycle();
  // The most stack the firmware has used since power-up: from RAMEND down to the lowest byte
  // written below the free gap between the static data and the stack.
  std::size_t stack_high_water() const;
  // Resets the chip went through that the harness did not ask for: the watchdog's.
  int unexpected_resets() const { return unexpected_resets_; }
  // Called after every reset (the harness's own and the watchdog's), before the firmware runs.
  void on_reset(Action action) { reset_observers_.push_back(std::move(action)); }

  // Calls `observer` after every firmware write to the I/O register at data address `address`.
  void observe_writes(std::uint16_t address, WriteObserver observer);
  // Reads an I/O register as the firmware would (through the module's read handler).
  std::uint8_t read_register(std::uint16_t address);

  std::vector<std::uint8_t> eeprom();
  void set_eeprom(const std::vector<std::uint8_t>& content);

  // Port pins by letter and bit ('D', 5): what the firmware drives, and driving an input. A
  // driven input keeps its level over the firmware's internal pull-up, as a driver's output does.
  bool pin_is_output(char port, int bit) const;
  bool pin_output_level(char port, int bit) const;
  void drive_pin(char port, int bit, bool level);

  // The simavr log lines seen so far (warnings and errors), for failure messages.
  const std::vector<std::string>& log() const { return log_; }

 private:
  struct Scheduled {
    Cycles at;
    std::uint64_t sequence;
    Action action;
  };
  struct Observed {
    Board* board;
    std::uint16_t address;
    avr_io_write_t original;
    void* original_param;
    std::vector<WriteObserver> observers;
  };

  static avr_cycle_count_t dispatch(avr_t* avr, avr_cycle_count_t when, void* param);
  static void reset_hook(avr_t* avr);
  static void write_hook(avr_t* avr, avr_io_addr_t address, std::uint8_t value, void* param);
  static void log_hook(avr_t* avr, int level, const char* format, va_list arguments);

  void release();
  void free_symbols();
  void arm_dispatch();
  Cycles run_due_actions(Cycles when);
  void after_reset();
  void apply_run_settings();
  // SRAM as it comes up on silicon: noise, here a pattern the stack's depth can be read from.
  void fill_sram();

  avr_t* avr_ = nullptr;
  // The ELF's symbols, as elf_read_firmware allocated them: the core's code-line table points
  // into them, so they go with the core.
  avr_symbol_t** symbols_ = nullptr;
  std::uint32_t symbol_count_ = 0;
  void (*mcu_reset_)(avr_t*) = nullptr;
  std::vector<Scheduled> queue_;  // a heap on (at, sequence)
  std::uint64_t next_sequence_ = 0;
  bool dispatching_ = false;
  bool harness_reset_ = false;
  int unexpected_resets_ = 0;
  std::vector<Action> reset_observers_;
  std::vector<std::unique_ptr<Observed>> observed_;
  std::vector<std::string> log_;
  // Per port letter, the input pins drive_pin() drives and their levels (simavr's "external"
  // state, which it applies in place of a pull-up).
  std::map<char, avr_ioport_external_t> driven_;
};

}  // namespace ballmouse::sim
