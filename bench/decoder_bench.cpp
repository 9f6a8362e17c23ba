// Decoder throughput per family: MB/s over an emulator-made stream, and ns per motion packet over
// a stream of nothing but motion. Streams come from the emulator run against the virtual host,
// so they hold exactly what a real session holds (banners, echoes, buttons, motion).
#include <benchmark/benchmark.h>

#include <string>

#include "host/emulator/runner.h"
#include "protocol/auto_decoder.h"

namespace {

using namespace ballmouse;

std::string device_stream(const char* model, bool held_motion) {
  auto device = emulator::make_device(model);
  std::vector<emulator::ScriptStep> script;
  if (held_motion) {
    // Every axis off-centre and changing every 10 ms for a minute, so the device sends motion
    // packets as fast as its pulse allows: the stream is nearly all motion after the init.
    for (int step = 0; step < 6000; ++step) {
      emulator::ScriptStep moving;
      moving.at = 5 * emulator::kSecond + step * 10 * emulator::kMillisecond;
      const auto value = static_cast<std::int16_t>(100 + step % 50);
      moving.raw = std::array<std::int16_t, kAxisCount>{value, static_cast<std::int16_t>(-value),
                                                        value, static_cast<std::int16_t>(-value),
                                                        value, static_cast<std::int16_t>(-value)};
      script.push_back(moving);
    }
  }
  emulator::Player player(*device, script);
  const bool compressed = std::string(model) == "magellan-turbo";
  return emulator::run_with_virtual_host(*device, player, 65 * emulator::kSecond, compressed);
}

template <typename Decoder>
void decode_stream(benchmark::State& state, const std::string& stream) {
  std::int64_t motions = 0;
  for (auto _ : state) {
    Decoder decoder;
    for (const char byte : stream) {
      EventBuffer events;
      decoder.feed(static_cast<std::uint8_t>(byte), events);
      for (std::uint8_t i = 0; i < events.count; ++i) {
        motions += events.events[i].type == EventType::motion;
      }
      benchmark::DoNotOptimize(events);
    }
  }
  state.SetBytesProcessed(static_cast<std::int64_t>(state.iterations() * stream.size()));
  state.counters["motion_packets"] =
      benchmark::Counter(static_cast<double>(motions), benchmark::Counter::kAvgIterations);
  state.counters["time_per_motion"] = benchmark::Counter(
      static_cast<double>(motions), benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}

template <typename Decoder>
void register_family(const char* family, const char* model) {
  const std::string tour = device_stream(model, false);
  const std::string motion = device_stream(model, true);
  benchmark::RegisterBenchmark(
      (std::string(family) + "/tour/" + model).c_str(),
      [tour](benchmark::State& state) { decode_stream<Decoder>(state, tour); });
  benchmark::RegisterBenchmark(
      (std::string(family) + "/motion/" + model).c_str(),
      [motion](benchmark::State& state) { decode_stream<Decoder>(state, motion); });
}

}  // namespace

int main(int argc, char** argv) {
  register_family<SpaceballDecoder>("spaceball", "4000flx");
  register_family<SpaceballDecoder>("spaceball", "3003");
  register_family<MagellanDecoder>("magellan", "magellan");
  register_family<MagellanDecoder>("magellan", "magellan-turbo");
  register_family<SpaceOrbDecoder>("spaceorb", "spaceorb");
  register_family<AutoDecoder>("auto", "4000flx");
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
