// `ballmouse bridge bootloader` and `ballmouse bridge flash [FILE.hex]`, with --board and
// --timeout: the bridge's bootloader request (feature report 0x43, docs/bridge.md §6.1), the
// board's bootloader found on USB (bootloader_finder.h), the Debian program that writes through
// it (bridge_boards.h), and the bridge waited for once it runs the new firmware. The .hex and the
// program are checked before anything is sent, so a wrong file never erases the chip.
#include <chrono>
#include <iomanip>
#include <iostream>
#include <memory>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include <CLI/CLI.hpp>

#include "bootloader_finder.h"
#include "bridge_boards.h"
#include "bridge_lookup.h"
#include "command_line.h"
#include "commands.h"
#include "flash_image.h"
#include "host/input/hid_bridge.h"
#include "host/input/hid_enumeration.h"
#include "host/input/hid_hidapi_backend.h"
#include "program_runner.h"

namespace ballmouse {
namespace {

constexpr const char* kDefaultFirmware = "build/firmware/ballmouse-bridge.hex";
constexpr double kDefaultTimeoutSeconds = 10;
constexpr std::chrono::milliseconds kBridgePollPeriod{200};

struct FlashOptions {
  std::string file = kDefaultFirmware;
  std::string board = "pro_micro";
  std::string port;  // Caterina's serial port, when it is already known
  double timeout_seconds = kDefaultTimeoutSeconds;
};

std::string seconds_text(double seconds) {
  std::ostringstream out;
  out << seconds << " s";
  return out.str();
}

std::chrono::milliseconds timeout_of(const FlashOptions& options) {
  return std::chrono::milliseconds(static_cast<long long>(options.timeout_seconds * 1000));
}

std::string where(const WaitingBootloader& waiting) {
  return waiting.port.empty() ? "USB device " + waiting.usb_device
                              : waiting.port + " (USB device " + waiting.usb_device + ")";
}

// The bootloader already waiting, or the bridge asked to enter it and the bootloader waited for.
std::optional<WaitingBootloader> reach_bootloader(const BridgeBoard& board,
                                                  const std::string& bridge_path,
                                                  std::chrono::milliseconds timeout) {
  if (auto waiting = find_waiting_bootloader(board)) {
    std::cout << board.bootloader_name << " is already waiting at " << where(*waiting) << '\n';
    return waiting;
  }
  const std::unique_ptr<input::HidBackend> backend = input::make_hidapi_backend();
  input::HidDeviceEntry entry;
  const std::unique_ptr<input::HidDevice> device = open_bridge(*backend, bridge_path, entry);
  if (!device) {
    std::cerr << kBridgePrefix << "nor is " << board.bootloader_name
              << " waiting; to flash a bridge without firmware, " << board.by_hand << '\n';
    return std::nullopt;
  }
  std::string error;
  if (!input::request_bridge_bootloader(*device, error)) {
    std::cerr << kBridgePrefix << entry.path << ": " << error << "; " << board.by_hand << '\n';
    return std::nullopt;
  }
  std::cout << "asked the bridge at " << entry.path << " to enter " << board.bootloader_name
            << '\n';
  auto waiting = wait_for_bootloader(board, timeout);
  if (!waiting) {
    std::ostringstream ids;
    for (const UsbIds& id : board.bootloader_ids)
      ids << ' ' << input::vendor_product_text(id.vendor, id.product);
    std::cerr << kBridgePrefix << board.bootloader_name << " did not appear within "
              << seconds_text(std::chrono::duration<double>(timeout).count())
              << " (looked for USB IDs" << ids.str() << "); is --board " << board.name
              << " right? Otherwise " << board.by_hand << '\n';
    return std::nullopt;
  }
  std::cout << board.bootloader_name << " is waiting at " << where(*waiting) << '\n';
  return waiting;
}

// The program runs, in steps: DFU needs erase, flash and start as three calls.
std::vector<std::vector<std::string>> program_steps(const BridgeBoard& board,
                                                    const std::string& port,
                                                    const std::string& file) {
  switch (board.bootloader) {
    case Bootloader::caterina:
      return {{"-c", "avr109", "-p", "m32u4", "-P", port, "-U", "flash:w:" + file + ":i"}};
    case Bootloader::halfkay:
      return {{"--mcu=atmega32u4", "-w", "-v", file}};
    case Bootloader::dfu:
      return {{"atmega32u4", "erase"}, {"atmega32u4", "flash", file}, {"atmega32u4", "start"}};
  }
  return {};
}

bool verification_failed(const std::string& output) {
  // avrdude's and dfu-programmer's words for a failed read-back.
  for (const char* sign : {"verification error", "verification mismatch", "did not validate"}) {
    if (output.find(sign) != std::string::npos) return true;
  }
  return false;
}

std::string release_text(std::uint16_t release) {
  std::ostringstream out;
  out << std::hex << (release >> 8) << '.' << std::setw(2) << std::setfill('0') << (release & 0xFF);
  return out.str();
}

// Waits for a bridge to enumerate and prints it; false when none came within `timeout`.
bool wait_for_bridge(std::chrono::milliseconds timeout) {
  const std::unique_ptr<input::HidBackend> backend = input::make_hidapi_backend();
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  for (;;) {
    const auto bridges = input::find_bridges(input::select_6dof_devices(backend->enumerate()));
    if (!bridges.empty()) {
      const input::HidDeviceEntry& bridge = bridges.front();
      std::cout << "the bridge is back at " << bridge.path << ", firmware release "
                << release_text(bridge.release) << '\n';
      return true;
    }
    if (std::chrono::steady_clock::now() >= deadline) return false;
    std::this_thread::sleep_for(kBridgePollPeriod);
  }
}

int run_bootloader(const FlashOptions& options, const std::string& bridge_path) {
  const BridgeBoard& board = *find_bridge_board(options.board);
  return reach_bootloader(board, bridge_path, timeout_of(options)) ? kExitSuccess : kExitFailure;
}

int run_flash(const FlashOptions& options, const std::string& bridge_path) {
  const BridgeBoard& board = *find_bridge_board(options.board);
  if (!options.port.empty() && board.bootloader != Bootloader::caterina) {
    std::cerr << kBridgePrefix << "--port names Caterina's serial port; " << board.name << " has "
              << board.bootloader_name << ", which is found on USB\n";
    return kExitUsage;
  }
  FlashImage image;
  std::string error;
  if (!read_flash_image(options.file, board.bootloader_start, image, error)) {
    std::cerr << kBridgePrefix << error << "; nothing was erased\n";
    return kExitFailure;
  }
  const auto program = find_program(std::string(board.program));
  if (!program) {
    std::cerr << kBridgePrefix << board.program << " not found on PATH: install Debian's "
              << board.package << " (apt-get install " << board.package
              << "); nothing was erased\n";
    return kExitFailure;
  }

  WaitingBootloader waiting{{}, options.port};
  if (options.port.empty()) {
    const auto reached = reach_bootloader(board, bridge_path, timeout_of(options));
    if (!reached) return kExitFailure;
    waiting = *reached;
  }
  std::cout << "writing " << options.file << " (" << image.byte_count << " bytes) with " << *program
            << '\n';
  std::cout.flush();
  for (const std::vector<std::string>& step : program_steps(board, waiting.port, options.file)) {
    const ProgramResult result = run_program(*program, step, timeout_of(options));
    if (result.exit_status == 0) continue;
    if (!result.output.empty() && result.output.back() != '\n') std::cerr << '\n';
    std::string what = std::string(board.program) + " failed (exit status " +
                       std::to_string(result.exit_status) + ")";
    if (result.stalled) {
      what = std::string(board.program) + " made no progress for " +
             seconds_text(options.timeout_seconds) +
             " and was stopped (was the board "
             "unplugged or reset?)";
    } else if (verification_failed(result.output)) {
      what = "verification failed: the flash does not hold the file";
    }
    std::cerr << kBridgePrefix << what
              << ". The bridge may hold no working firmware now; the bootloader then stays "
                 "until it is written again, so run this command again. If it does not find "
                 "the bootloader, "
              << board.by_hand << '\n';
    return kExitFailure;
  }
  std::cout << (board.reads_back ? "written and verified\n"
                                 : "written (HalfKay cannot read the flash back to verify it)\n");
  if (!wait_for_bridge(timeout_of(options))) {
    std::cerr << kBridgePrefix << "the bridge did not come back within "
              << seconds_text(options.timeout_seconds)
              << "; unplug it and plug it in again. If it still does not show up, " << board.by_hand
              << '\n';
    return kExitFailure;
  }
  return kExitSuccess;
}

std::vector<std::string> board_names() {
  std::vector<std::string> names;
  for (const BridgeBoard& board : bridge_boards())
    names.emplace_back(board.name);
  return names;
}

void add_common_options(CLI::App& command, FlashOptions& options) {
  command.add_option("--board", options.board, "The board, whose bootloader is used")
      ->check(CLI::IsMember(board_names()))
      ->capture_default_str();
  command
      .add_option("--timeout", options.timeout_seconds,
                  "Seconds to wait at each step: for the bootloader, for the programmer's "
                  "progress, for the bridge to come back")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
}

}  // namespace

void add_bridge_flash_commands(CLI::App& bridge, const std::string& bridge_path, int& exit_code) {
  auto options = std::make_shared<FlashOptions>();
  CLI::App* bootloader =
      bridge.add_subcommand("bootloader", "Make the bridge enter its bootloader, and wait for it")
          ->fallthrough();
  add_common_options(*bootloader, *options);
  bootloader->callback(
      [options, &bridge_path, &exit_code] { exit_code = run_bootloader(*options, bridge_path); });

  CLI::App* flash =
      bridge.add_subcommand("flash", "Write new firmware through the bridge's bootloader")
          ->fallthrough();
  flash->add_option("file", options->file, "The firmware, an Intel HEX file")
      ->capture_default_str();
  add_common_options(*flash, *options);
  flash->add_option("--port", options->port,
                    "Caterina's serial port, when it is already waiting there");
  flash->callback(
      [options, &bridge_path, &exit_code] { exit_code = run_flash(*options, bridge_path); });
}

}  // namespace ballmouse
