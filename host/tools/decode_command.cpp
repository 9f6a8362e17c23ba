// `ballmouse decode [--protocol auto|spaceball|magellan|spaceorb] [FILE|-]`: raw serial bytes
// in, one JSON object per event out, in stream order.
#include <cerrno>
#include <cstring>
#include <fstream>
#include <iostream>
#include <memory>
#include <string>

#include <CLI/CLI.hpp>

#include "command_line.h"
#include "commands.h"
#include "event_json.h"
#include "host/common/json_text.h"
#include "stream_decoder.h"

namespace ballmouse {

namespace {

struct DecodeOptions {
  std::string protocol = "auto";
  std::string input = "-";
  bool stats = false;
};

void print_events(const EventBuffer& events) {
  for (std::uint8_t i = 0; i < events.count; ++i) {
    std::cout << to_json_line(event_to_json(events.events[i])) << '\n';
  }
}

int run_decode(const DecodeOptions& options) {
  std::ifstream file;
  std::istream* input = &std::cin;
  if (options.input != "-") {
    file.open(options.input, std::ios::binary);
    if (!file) {
      std::cerr << "ballmouse decode: cannot read " << options.input << ": " << std::strerror(errno)
                << '\n';
      return 1;
    }
    input = &file;
  }

  StreamDecoder decoder(options.protocol);
  char buffer[4096];
  while (*input) {
    input->read(buffer, sizeof buffer);
    for (std::streamsize i = 0; i < input->gcount(); ++i) {
      EventBuffer events;
      decoder.feed(static_cast<std::uint8_t>(buffer[i]), events);
      print_events(events);
    }
  }
  if (input->bad()) {
    std::cerr << "ballmouse decode: read error on " << options.input << '\n';
    return 1;
  }
  EventBuffer events;
  decoder.finish(events);
  print_events(events);
  std::cout.flush();

  if (options.stats) {
    const DecoderStats& stats = decoder.stats();
    std::cerr << "packets " << stats.packets << ", errors " << stats.errors << ", discarded bytes "
              << stats.discarded_bytes << '\n';
  }
  return 0;
}

}  // namespace

void add_decode_command(CLI::App& app, int& exit_code) {
  auto options = std::make_shared<DecodeOptions>();
  CLI::App* command =
      app.add_subcommand("decode", "Decode raw serial bytes into JSON lines, one event a line");
  command->add_option("--protocol", options->protocol, "Protocol family of the bytes")
      ->transform(one_of(StreamDecoder::protocol_names()))
      ->capture_default_str();
  command->add_option("input", options->input, "File of raw bytes, or - for standard input")
      ->capture_default_str();
  command->add_flag("--stats", options->stats, "Print packet and error counts on stderr");
  command->callback([options, &exit_code] { exit_code = run_decode(*options); });
}

}  // namespace ballmouse
