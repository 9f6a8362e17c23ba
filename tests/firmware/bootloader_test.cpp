// The bootloader request, feature report 0x43 (docs/bridge.md §6.1), on every board's build:
// with the magic payload the bridge answers, detaches, and hands over to its bootloader the way
// that bootloader expects (Caterina: its boot key in RAM, then a watchdog reset; HalfKay and
// the factory DFU: a jump to their first instruction with the chip quiet); with anything else
// nothing happens.
#include <gtest/gtest.h>

#include <cstdint>
#include <ostream>
#include <string>
#include <vector>

#include "protocol/hid_reports.h"
#include "tests/firmware/harness/simulated_bridge.h"

namespace ballmouse::sim {
namespace {

// The facts each bootloader checks, as firmware/board.h's rows should meet them.
struct BoardCase {
  const char* board;
  bool caterina;          // boot key, then watchdog reset; otherwise a jump
  std::uint16_t address;  // Caterina's boot key address, or the bootloader's flash address
};

// Names the case in test listings by its board.
void PrintTo(const BoardCase& board, std::ostream* out) {
  *out << board.board;
}

constexpr BoardCase kBoards[] = {
    {"pro_micro", true, 0x0800},
    {"leonardo", true, 0x0800},
    {"teensy2", false, 0x7E00},
    {"dfu", false, 0x7000},
};

constexpr std::uint16_t kCaterinaBootKey = 0x7777;
// ATmega32U4 data addresses (datasheet 31).
constexpr std::uint16_t kWdtcsr = 0x60;
constexpr std::uint16_t kTimsk0 = 0x6E;
constexpr std::uint16_t kUcsr1b = 0xC9;
constexpr std::uint16_t kUsbcon = 0xD8;
constexpr std::uint8_t kWde = 1 << 3;
// A request's status stage, 20 ms, then 250 ms detached (docs/bridge.md §6.1), with margin.
constexpr Cycles kHandedOverWithin = milliseconds(600);

std::vector<std::uint8_t> request(std::uint32_t magic) {
  return {kBootloaderReportId, static_cast<std::uint8_t>(magic),
          static_cast<std::uint8_t>(magic >> 8), static_cast<std::uint8_t>(magic >> 16),
          static_cast<std::uint8_t>(magic >> 24)};
}

std::uint16_t ram_word(avr_t* avr, std::uint16_t address) {
  return static_cast<std::uint16_t>(avr->data[address] | avr->data[address + 1] << 8);
}

class BootloaderTest : public testing::TestWithParam<BoardCase> {
 protected:
  BootloaderTest()
      : bridge_(std::string(BALLMOUSE_BOARD_ELF_DIR) + "/ballmouse-bridge-" + GetParam().board +
                ".elf") {
    // Flash past the firmware is blank; a jump there finds a one-instruction loop
    // (`rjmp .-2`) standing in for the bootloader, so the core stays put where it landed.
    if (!GetParam().caterina) {
      bridge_.board().avr()->flash[GetParam().address] = 0xFF;
      bridge_.board().avr()->flash[GetParam().address + 1] = 0xCF;
    }
    bridge_.board().observe_writes(kWdtcsr, [this](const Board::RegisterWrite& write) {
      if (!(write.value & kWde) || !requested_) return;
      watchdog_armed_ = true;
      // Only Caterina's address is in RAM; the others are where flash jumps to.
      if (GetParam().caterina)
        key_when_armed_ = ram_word(bridge_.board().avr(), GetParam().address);
      attached_when_armed_ = bridge_.usb().attached();
    });
    bridge_.board().on_reset([this] { reset_after_request_ = requested_; });
  }

  void TearDown() override {
    if (HasFailure()) {
      for (const std::string& line : bridge_.board().log())
        std::fputs(("  simavr: " + line).c_str(), stderr);
    }
  }

  bool at_bootloader() { return bridge_.board().avr()->pc == GetParam().address; }

  SimulatedBridge bridge_;
  bool requested_ = false;
  bool watchdog_armed_ = false;
  std::uint16_t key_when_armed_ = 0;
  bool attached_when_armed_ = true;
  bool reset_after_request_ = false;
};

TEST_P(BootloaderTest, TheRequestDetachesAndEntersTheBootloader) {
  ASSERT_TRUE(bridge_.enumerate().ok());
  requested_ = true;
  const ControlResult answer =
      bridge_.set_report(ReportType::feature, request(kBootloaderRequestMagic));
  ASSERT_TRUE(answer.ok()) << "the request was not answered: " << outcome_name(answer.outcome);
  Board& board = bridge_.board();

  if (GetParam().caterina) {
    ASSERT_TRUE(
        board.run_until([this] { return reset_after_request_; }, board.now() + kHandedOverWithin))
        << "no reset within 600 ms of the request";
    EXPECT_TRUE(watchdog_armed_) << "the reset did not come from the watchdog";
    EXPECT_EQ(key_when_armed_, kCaterinaBootKey) << "the boot key was not in place";
    EXPECT_FALSE(attached_when_armed_) << "still attached when the watchdog was armed";
    EXPECT_EQ(board.unexpected_resets(), 1);
  } else {
    ASSERT_TRUE(
        board.run_until([this] { return at_bootloader(); }, board.now() + kHandedOverWithin))
        << "the core never reached 0x" << std::hex << GetParam().address;
    EXPECT_FALSE(bridge_.usb().attached()) << "still attached in the bootloader";
    EXPECT_EQ(board.avr()->sreg[S_I], 0) << "interrupts still on";
    EXPECT_EQ(board.read_register(kWdtcsr) & kWde, 0) << "the watchdog would reset the chip";
    EXPECT_EQ(board.read_register(kUsbcon), 0);
    EXPECT_EQ(board.read_register(kTimsk0), 0);
    EXPECT_EQ(board.read_register(kUcsr1b), 0);
    board.run_for(milliseconds(1000));
    EXPECT_TRUE(at_bootloader()) << "left the bootloader";
    EXPECT_EQ(board.unexpected_resets(), 0);
  }
}

TEST_P(BootloaderTest, WithoutTheMagicValueNothingHappens) {
  ASSERT_TRUE(bridge_.enumerate().ok());
  requested_ = true;
  for (const std::uint32_t wrong : {0u, kBootloaderRequestMagic ^ 1u, ~kBootloaderRequestMagic}) {
    EXPECT_EQ(bridge_.set_report(ReportType::feature, request(wrong)).outcome, Outcome::stall);
  }
  std::vector<std::uint8_t> longer = request(kBootloaderRequestMagic);
  longer.push_back(0);
  EXPECT_EQ(bridge_.set_report(ReportType::feature, longer).outcome, Outcome::stall);

  Board& board = bridge_.board();
  bool reached = false;
  board.run_until([&] { return reached = reached || at_bootloader(); },
                  board.now() + kHandedOverWithin);
  EXPECT_FALSE(reached);
  EXPECT_EQ(board.unexpected_resets(), 0);
  EXPECT_EQ(bridge_.usb().detach_count(), 0);
  EXPECT_TRUE(bridge_.usb().attached());
  const ControlResult read =
      bridge_.get_report(ReportType::feature, kBootloaderReportId, 1 + kBootloaderRequestLength);
  ASSERT_TRUE(read.ok()) << outcome_name(read.outcome);
  EXPECT_EQ(read.data, (std::vector<std::uint8_t>{kBootloaderReportId, 0, 0, 0, 0}));
}

INSTANTIATE_TEST_SUITE_P(Boards, BootloaderTest, testing::ValuesIn(kBoards),
                         [](const testing::TestParamInfo<BoardCase>& board) {
                           return std::string(board.param.board);
                         });

}  // namespace
}  // namespace ballmouse::sim
