#include "board.h"

#include <algorithm>
#include <cstdarg>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <mutex>
#include <stdexcept>

extern "C" {
#include <avr_eeprom.h>
#include <avr_ioport.h>
#include <avr_uart.h>
#include <sim_elf.h>
}

namespace ballmouse::sim {

namespace {

// Log lines kept per board: enough to explain a failure, bounded for long runs.
constexpr std::size_t kMaxLogLines = 200;
// What SRAM holds after a harness power cycle, so that a firmware reading memory it never
// initialised shows it.
constexpr std::uint8_t kPowerUpSramPattern = 0xA5;

// The global simavr logger knows the core only by pointer.
std::mutex registry_mutex;
std::map<const avr_t*, Board*>& registry() {
  static std::map<const avr_t*, Board*> boards;
  return boards;
}

Board* board_of(const avr_t* avr) {
  std::lock_guard lock(registry_mutex);
  const auto found = registry().find(avr);
  return found == registry().end() ? nullptr : found->second;
}

bool later(const auto& a, const auto& b) {
  return a.at != b.at ? a.at > b.at : a.sequence > b.sequence;
}

// The PORTx, DDRx and PINx of one port, from simavr's port state.
avr_ioport_state_t port_state(avr_t* avr, char port) {
  avr_ioport_state_t state{};
  avr_ioctl(avr, AVR_IOCTL_IOPORT_GETSTATE(port), &state);
  return state;
}

void sleep_without_waiting(avr_t*, avr_cycle_count_t) {}

}  // namespace

std::string bridge_elf_path() {
  if (const char* path = std::getenv("BALLMOUSE_BRIDGE_ELF"); path && *path) return path;
  return BALLMOUSE_BRIDGE_ELF;
}

Board::Board(const std::string& elf_path) {
  // Before the ELF is read: the loader logs through it too.
  avr_global_logger_set(&Board::log_hook);
  elf_firmware_t firmware{};
  if (elf_read_firmware(elf_path.c_str(), &firmware) != 0) {
    throw std::runtime_error("cannot read the firmware ELF " + elf_path +
                             " (build the `firmware` target first)");
  }
  symbols_ = firmware.symbol;
  symbol_count_ = firmware.symbolcount;
  avr_ = avr_make_mcu_by_name("atmega32u4");
  if (!avr_) {
    std::free(firmware.flash);
    std::free(firmware.eeprom);
    free_symbols();
    throw std::runtime_error("this simavr has no atmega32u4 core");
  }
  {
    std::lock_guard lock(registry_mutex);
    registry()[avr_] = this;
  }
  avr_init(avr_);
  // docs/testing.md §5.2: the frequency first; the ELF overrides it only with a .mmcu note.
  avr_->frequency = kCpuFrequency;
  avr_load_firmware(avr_, &firmware);
  std::free(firmware.flash);
  std::free(firmware.eeprom);
  if (avr_->frequency != kCpuFrequency) {
    const std::string asked = std::to_string(avr_->frequency);
    release();
    throw std::runtime_error("the firmware ELF asks for " + asked +
                             " Hz; the bridge runs at 16 MHz");
  }
  mcu_reset_ = avr_->reset;
  avr_->reset = &Board::reset_hook;
  apply_run_settings();
  fill_sram();
}

Board::~Board() {
  release();
}

void Board::release() {
  {
    std::lock_guard lock(registry_mutex);
    registry().erase(avr_);
  }
  avr_terminate(avr_);
  // avr_terminate() frees what the core holds, not the core itself (avr_core_allocate).
  std::free(avr_);
  free_symbols();
}

void Board::free_symbols() {
  for (std::uint32_t i = 0; i < symbol_count_; ++i)
    std::free(symbols_[i]);
  std::free(symbols_);
  symbols_ = nullptr;
  symbol_count_ = 0;
}

// docs/testing.md §5.5: without these two the simulation sleeps in step with the wall clock.
void Board::apply_run_settings() {
  avr_->sleep = &sleep_without_waiting;
  std::uint32_t flags = 0;
  avr_ioctl(avr_, AVR_IOCTL_UART_SET_FLAGS('1'), &flags);
}

bool Board::stopped() const {
  return avr_->state == cpu_Done || avr_->state == cpu_Crashed;
}

std::string Board::stop_reason() const {
  char text[64];
  if (avr_->state == cpu_Crashed) {
    std::snprintf(text, sizeof text, "the firmware crashed at PC 0x%04x", avr_->pc);
    return text;
  }
  if (avr_->state == cpu_Done) {
    std::snprintf(text, sizeof text, "the firmware stopped (sleep with interrupts off) at 0x%04x",
                  avr_->pc);
    return text;
  }
  return {};
}

bool Board::step() {
  if (stopped()) return false;
  avr_run(avr_);
  return !stopped();
}

bool Board::run_until(Cycles cycle) {
  // Sleeping jumps to the next cycle timer; this one makes the jump stop here.
  if (cycle > now()) at(cycle, [] {});
  while (now() < cycle) {
    if (!step()) return false;
  }
  return true;
}

bool Board::run_until(const std::function<bool()>& done, Cycles deadline) {
  if (deadline > now()) at(deadline, [] {});
  while (!done()) {
    if (now() >= deadline || !step()) return done();
  }
  return true;
}

void Board::at(Cycles cycle, Action action) {
  queue_.push_back({cycle, next_sequence_++, std::move(action)});
  std::push_heap(queue_.begin(), queue_.end(), [](auto& a, auto& b) { return later(a, b); });
  // Inside dispatch() the return value re-arms the timer; registering there would add a second.
  if (!dispatching_) arm_dispatch();
}

void Board::every(Cycles period, std::function<bool()> action) {
  at(now() + period, [this, period, action = std::move(action)]() mutable {
    if (action()) every(period, std::move(action));
  });
}

void Board::arm_dispatch() {
  if (queue_.empty()) return;
  const Cycles next = std::max(queue_.front().at, now() + 1);
  avr_cycle_timer_register(avr_, next - now(), &Board::dispatch, this);
}

Cycles Board::run_due_actions(Cycles when) {
  while (!queue_.empty() && queue_.front().at <= when) {
    std::pop_heap(queue_.begin(), queue_.end(), [](auto& a, auto& b) { return later(a, b); });
    Action action = std::move(queue_.back().action);
    queue_.pop_back();
    action();
  }
  if (queue_.empty()) return 0;
  return std::max<Cycles>(queue_.front().at, when + 1);
}

avr_cycle_count_t Board::dispatch(avr_t*, avr_cycle_count_t when, void* param) {
  auto* board = static_cast<Board*>(param);
  board->dispatching_ = true;
  const Cycles next = board->run_due_actions(when);
  board->dispatching_ = false;
  return next;
}

void Board::power_cycle() {
  if (dispatching_) throw std::logic_error("Board::power_cycle() from a scheduled action");
  harness_reset_ = true;
  avr_reset(avr_);
  harness_reset_ = false;
  fill_sram();
}

void Board::fill_sram() {
  std::fill(avr_->data + avr_->ioend + 1, avr_->data + avr_->ramend + 1, kPowerUpSramPattern);
}

std::size_t Board::stack_high_water() const {
  // The C runtime writes every byte of .data and .bss, so the first long run of the pattern
  // above the I/O registers is the free gap, and the first written byte above it is the deepest
  // the stack has gone (a frame's unwritten locals still hold the pattern, the gap's end not).
  constexpr std::size_t kGapRun = 32;
  std::size_t address = avr_->ioend + 1;
  for (std::size_t run = 0; address <= avr_->ramend && run < kGapRun; ++address)
    run = avr_->data[address] == kPowerUpSramPattern ? run + 1 : 0;
  while (address <= avr_->ramend && avr_->data[address] == kPowerUpSramPattern)
    ++address;
  return avr_->ramend + 1 - address;
}

// avr_reset() has already dropped every cycle timer when it calls the core's reset.
void Board::reset_hook(avr_t* avr) {
  Board* board = board_of(avr);
  board->mcu_reset_(avr);
  if (!board->harness_reset_) ++board->unexpected_resets_;
  board->after_reset();
}

void Board::after_reset() {
  // The I/O modules reset after this hook, so the UART flags are set again just after.
  at(now(), [this] { apply_run_settings(); });
  for (const Action& observer : reset_observers_)
    observer();
}

void Board::observe_writes(std::uint16_t address, WriteObserver observer) {
  for (auto& observed : observed_) {
    if (observed->address == address) {
      observed->observers.push_back(std::move(observer));
      return;
    }
  }
  auto& slot = avr_->io[AVR_DATA_TO_IO(address)].w;
  auto observed = std::make_unique<Observed>(Observed{this, address, slot.c, slot.param, {}});
  observed->observers.push_back(std::move(observer));
  slot.c = &Board::write_hook;
  slot.param = observed.get();
  observed_.push_back(std::move(observed));
}

void Board::write_hook(avr_t* avr, avr_io_addr_t address, std::uint8_t value, void* param) {
  auto* observed = static_cast<Observed*>(param);
  Board* board = observed->board;
  RegisterWrite write{value, board->read_register(address), 0};
  if (observed->original) {
    observed->original(avr, address, value, observed->original_param);
  } else {
    avr->data[address] = value;
  }
  write.after = board->read_register(address);
  for (const WriteObserver& observer : observed->observers)
    observer(write);
}

std::uint8_t Board::read_register(std::uint16_t address) {
  const auto& slot = avr_->io[AVR_DATA_TO_IO(address)].r;
  return slot.c ? slot.c(avr_, address, slot.param) : avr_->data[address];
}

std::vector<std::uint8_t> Board::eeprom() {
  std::vector<std::uint8_t> content(avr_->e2end + 1);
  avr_eeprom_desc_t desc{content.data(), 0, static_cast<std::uint32_t>(content.size())};
  avr_ioctl(avr_, AVR_IOCTL_EEPROM_GET, &desc);
  // GET hands back a pointer into the model's own storage.
  std::copy(desc.ee, desc.ee + content.size(), content.begin());
  return content;
}

void Board::set_eeprom(const std::vector<std::uint8_t>& content) {
  std::vector<std::uint8_t> copy = content;
  avr_eeprom_desc_t desc{copy.data(), 0, static_cast<std::uint32_t>(copy.size())};
  avr_ioctl(avr_, AVR_IOCTL_EEPROM_SET, &desc);
}

bool Board::pin_is_output(char port, int bit) const {
  return (port_state(avr_, port).ddr >> bit) & 1;
}

bool Board::pin_output_level(char port, int bit) const {
  return (port_state(avr_, port).port >> bit) & 1;
}

void Board::drive_pin(char port, int bit, bool level) {
  // simavr 1.6 raises a pulled-up input to 1 on every write to its PORT register unless the pin
  // has an external level: record this one as the pin's external level too.
  avr_ioport_external_t& external = driven_[port];
  const unsigned mask = 1u << bit;
  external.name = static_cast<unsigned>(port) & 0x7f;
  external.mask = (external.mask | mask) & 0xff;
  external.value = (level ? external.value | mask : external.value & ~mask) & 0xff;
  avr_ioctl(avr_, AVR_IOCTL_IOPORT_SET_EXTERNAL(port), &external);
  avr_irq_t* irq = avr_io_getirq(avr_, AVR_IOCTL_IOPORT_GETIRQ(port), bit);
  if (irq) avr_raise_irq(irq, level ? 1 : 0);
}

void Board::log_hook(avr_t* avr, int level, const char* format, va_list arguments) {
  Board* board = avr ? board_of(avr) : nullptr;
  if (level > LOG_WARNING) return;
  char line[256];
  std::vsnprintf(line, sizeof line, format, arguments);
  if (std::getenv("BALLMOUSE_SIM_LOG")) std::fputs(line, stderr);
  if (board && board->log_.size() < kMaxLogLines) board->log_.emplace_back(line);
}

}  // namespace ballmouse::sim
