// `ballmouse hid-decode --descriptor FILE [--vid N --pid N] [REPORTS|-]`: parses a HID report
// descriptor (raw binary, or hex text with any whitespace), prints the layout it found on
// stderr, then decodes input reports (hex text, one a line, the report ID first when the
// descriptor uses IDs) into JSON lines on stdout in the schema of `ballmouse decode`
// (docs/hid-devices.md §6.5):
//   {"type":"motion","axes":[tx,ty,tz,rx,ry,rz]}  canonical frame, device units
//   {"type":"buttons","mask":N}                    bit n - 1 = Button usage n, on change
// A malformed descriptor is one line on stderr and exit status 1.
#include <cctype>
#include <cerrno>
#include <cstring>
#include <fstream>
#include <iostream>
#include <iterator>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include "commands.h"
#include "host/common/json_text.h"
#include "host/input/hid_descriptor_parser.h"
#include "host/input/hid_device_table.h"
#include "host/input/hid_layout.h"
#include "host/input/hid_report_decoder.h"

namespace ballmouse {

namespace {

using input::HidReportDecoder;

struct HidDecodeOptions {
  std::string descriptor;
  std::string reports = "-";
  std::string vendor_id;
  std::string product_id;
};

bool is_hex_text(const std::string& text) {
  bool digits = false;
  for (const char c : text) {
    const auto byte = static_cast<unsigned char>(c);
    if (std::isxdigit(byte) != 0) {
      digits = true;
    } else if (std::isspace(byte) == 0) {
      return false;
    }
  }
  return digits;
}

// Hex digits in pairs; whitespace anywhere is ignored. Nothing for anything else.
std::optional<std::vector<std::uint8_t>> parse_hex(const std::string& text) {
  std::string digits;
  for (const char c : text) {
    const auto byte = static_cast<unsigned char>(c);
    if (std::isspace(byte) != 0) continue;
    if (std::isxdigit(byte) == 0) return std::nullopt;
    digits += c;
  }
  if (digits.size() % 2 != 0) return std::nullopt;
  std::vector<std::uint8_t> bytes;
  for (std::size_t i = 0; i < digits.size(); i += 2) {
    bytes.push_back(static_cast<std::uint8_t>(std::stoul(digits.substr(i, 2), nullptr, 16)));
  }
  return bytes;
}

// "0x256f" is hexadecimal, "9583" decimal (docs/hid-devices.md §6.5).
std::optional<std::uint16_t> parse_usb_id(const std::string& text) {
  const bool hex = text.size() > 2 && text[0] == '0' && (text[1] == 'x' || text[1] == 'X');
  const std::string digits = hex ? text.substr(2) : text;
  if (digits.empty()) return std::nullopt;
  for (const char c : digits) {
    const auto byte = static_cast<unsigned char>(c);
    if (hex ? std::isxdigit(byte) == 0 : std::isdigit(byte) == 0) return std::nullopt;
  }
  if (digits.size() > 6) return std::nullopt;
  const unsigned long value = std::stoul(digits, nullptr, hex ? 16 : 10);
  if (value > 0xFFFF) return std::nullopt;
  return static_cast<std::uint16_t>(value);
}

std::string motion_line(const HidReportDecoder& decoder) {
  nlohmann::ordered_json line;
  line["type"] = "motion";
  line["axes"] = decoder.axes();
  return to_json_line(line);
}

// Written by hand: the Enterprise's key numbers go past 64 bits (docs/hid-devices.md §2.4), past
// what a JSON library's integers hold, and JSON numbers may have any number of digits.
std::string buttons_line(const HidReportDecoder& decoder) {
  return R"({"type":"buttons","mask":)" + input::button_mask_decimal(decoder.buttons()) + "}";
}

int run_hid_decode(const HidDecodeOptions& options) {
  constexpr const char* kName = "ballmouse hid-decode: ";
  std::ifstream descriptor_file(options.descriptor, std::ios::binary);
  if (!descriptor_file) {
    std::cerr << kName << "cannot read " << options.descriptor << ": " << std::strerror(errno)
              << '\n';
    return 1;
  }
  const std::string descriptor_text{std::istreambuf_iterator<char>(descriptor_file),
                                    std::istreambuf_iterator<char>()};
  std::vector<std::uint8_t> descriptor_bytes(descriptor_text.begin(), descriptor_text.end());
  if (is_hex_text(descriptor_text)) {
    const std::optional<std::vector<std::uint8_t>> bytes = parse_hex(descriptor_text);
    if (!bytes) {
      std::cerr << kName << options.descriptor << ": odd number of hex digits\n";
      return 1;
    }
    descriptor_bytes = *bytes;
  }

  if (options.vendor_id.empty() != options.product_id.empty()) {
    std::cerr << kName << "--vid and --pid go together\n";
    return 1;
  }
  std::optional<std::uint16_t> vendor_id;
  std::optional<std::uint16_t> product_id;
  if (!options.vendor_id.empty()) {
    vendor_id = parse_usb_id(options.vendor_id);
    product_id = parse_usb_id(options.product_id);
    if (!vendor_id || !product_id) {
      std::cerr << kName << "--vid and --pid take numbers up to 0xffff (0x for hexadecimal)\n";
      return 1;
    }
  }

  input::HidDescriptor descriptor;
  input::HidParseError error;
  if (!input::parse_hid_descriptor(descriptor_bytes, descriptor, error)) {
    std::cerr << kName << "malformed report descriptor: " << error.to_string() << '\n';
    return 1;
  }
  input::HidLayout layout = input::find_hid_layout(descriptor);
  const bool usb_frame = vendor_id && input::uses_usb_frame(*vendor_id, *product_id);
  std::cerr << input::describe_layout(layout)
            << (usb_frame ? "frame: 3Dconnexion USB frame to canonical (docs/hid-devices.md §2.8)\n"
                          : "frame: HID values passed through unchanged\n");

  std::ifstream reports_file;
  std::istream* reports = &std::cin;
  if (options.reports != "-") {
    reports_file.open(options.reports);
    if (!reports_file) {
      std::cerr << kName << "cannot read " << options.reports << ": " << std::strerror(errno)
                << '\n';
      return 1;
    }
    reports = &reports_file;
  }

  HidReportDecoder decoder(std::move(layout), usb_frame ? kUsbAxisMap : kIdentityAxisMap);
  int status = 0;
  std::string line;
  for (int number = 1; std::getline(*reports, line); ++number) {
    if (line.find_first_not_of(" \t\r") == std::string::npos) continue;
    const std::optional<std::vector<std::uint8_t>> report = parse_hex(line);
    if (!report) {
      std::cerr << kName << "line " << number << " is not a report in hex\n";
      status = 1;
      continue;
    }
    const HidReportDecoder::Update update = decoder.decode(*report);
    if (update.motion) std::cout << motion_line(decoder) << '\n';
    if (update.buttons) std::cout << buttons_line(decoder) << '\n';
  }
  std::cout.flush();
  if (reports->bad()) {
    std::cerr << kName << "read error on " << options.reports << '\n';
    return 1;
  }
  return status;
}

}  // namespace

void add_hid_decode_command(CLI::App& app, int& exit_code) {
  auto options = std::make_shared<HidDecodeOptions>();
  CLI::App* command = app.add_subcommand(
      "hid-decode", "Parse a HID report descriptor and decode input reports into JSON lines");
  command
      ->add_option("--descriptor", options->descriptor,
                   "Report descriptor: raw binary, or hex text with any whitespace")
      ->required();
  command->add_option("--vid", options->vendor_id,
                      "Vendor ID (0x for hexadecimal), with --pid: selects the frame rule");
  command->add_option("--pid", options->product_id, "Product ID (0x for hexadecimal)");
  command
      ->add_option("reports", options->reports,
                   "Input reports in hex, one a line, report ID first; - for standard input")
      ->capture_default_str();
  command->callback([options, &exit_code] { exit_code = run_hid_decode(*options); });
}

}  // namespace ballmouse
