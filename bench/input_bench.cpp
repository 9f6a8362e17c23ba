// The latency each input source adds, event in to event out: from the moment the last byte of
// an event is handed to the OS (a pty for the serial source, a socket for spacenavd) or falls
// due (a replay) to the moment wait() returns it, plus the input mapping's cost per event.
// Counters p50_us, p99_us and max_us give the spread of the iterations.
//
// The serial source reaches the emulator's pty as any user's program does: a pty has no modem
// lines (docs/architecture.md §5.3), so the serial port opens it through termios.
#include <benchmark/benchmark.h>
#include <sys/socket.h>
#include <sys/un.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cstdlib>
#include <filesystem>
#include <memory>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "host/emulator/pty_link.h"
#include "host/emulator/runner.h"
#include "host/input/mapping.h"
#include "host/input/replay_source.h"
#include "host/input/serial_source.h"
#include "host/input/spacenav_source.h"
#include "protocol/spaceball_wire.h"

namespace {

using namespace ballmouse;
using input::Clock;
using input::InputEvent;

constexpr int kIterations = 2000;

// Waits for the first motion event; returns false after a second without one.
bool wait_for_motion(input::Source& source, std::vector<InputEvent>& events) {
  const auto deadline = Clock::now() + std::chrono::seconds(1);
  while (Clock::now() < deadline) {
    events.clear();
    source.wait(events, std::chrono::milliseconds(100));
    for (const InputEvent& event : events) {
      if (event.kind == InputEvent::Kind::motion) return true;
    }
  }
  return false;
}

// Reports the iterations' spread next to Google Benchmark's mean.
class Spread {
 public:
  void add(Clock::duration latency) {
    const double seconds = std::chrono::duration<double>(latency).count();
    samples_.push_back(seconds);
  }
  void report(benchmark::State& state) {
    if (samples_.empty()) return;
    std::sort(samples_.begin(), samples_.end());
    const auto at = [&](double fraction) {
      return samples_[static_cast<std::size_t>(fraction *
                                               static_cast<double>(samples_.size() - 1))] *
             1e6;
    };
    state.counters["p50_us"] = at(0.5);
    state.counters["p99_us"] = at(0.99);
    state.counters["max_us"] = samples_.back() * 1e6;
  }

 private:
  std::vector<double> samples_;
};

// A `D` packet of the Spaceball (docs/protocols.md §1.4), different every time.
std::string spaceball_motion_packet(int serial) {
  const auto value = static_cast<std::uint16_t>(100 + serial % 1000);
  const std::uint8_t payload[14] = {0x00,
                                    0x10,
                                    static_cast<std::uint8_t>(value >> 8),
                                    static_cast<std::uint8_t>(value),
                                    0,
                                    0,
                                    0,
                                    0,
                                    0,
                                    0,
                                    0,
                                    0,
                                    0,
                                    0};
  std::uint8_t packet[40];
  const std::size_t length = spaceball_encode_packet(
      'D', payload, sizeof payload, SpaceballCommMode::binary, packet, sizeof packet);
  return std::string(reinterpret_cast<const char*>(packet), length);
}

void BM_SerialSource(benchmark::State& state) {
  // The emulated 4000 FLX answers the probe and the init; then the benchmark takes the pty over
  // and writes motion packets itself, timing each one through to wait().
  const auto link =
      std::filesystem::temp_directory_path() / ("ballmouse-bench-tty-" + std::to_string(getpid()));
  emulator::PtyLink pty;
  pty.link_at(link);
  auto device = emulator::make_device("4000flx");
  std::istringstream still("{\"t\":0.1,\"axes\":[0,0,0,0,0,0]}\n");
  emulator::Player player(*device, emulator::parse_script(still, device->family()));
  std::atomic<bool> stop{false};
  emulator::PtyRunOptions options;
  options.should_stop = [&stop] { return stop.load(); };
  std::thread runner([&] { emulator::run_on_pty(*device, player, pty, options); });

  input::SerialSource source(link.string());
  std::vector<InputEvent> events;
  bool connected = false;
  for (const auto deadline = Clock::now() + std::chrono::seconds(15);
       !connected && Clock::now() < deadline;) {
    source.wait(events, std::chrono::milliseconds(100));
    for (const InputEvent& event : events)
      connected |= event.kind == InputEvent::Kind::connected;
  }
  stop = true;
  runner.join();
  if (!connected) {
    state.SkipWithError("the emulated Spaceball was not found");
    return;
  }
  std::this_thread::sleep_for(std::chrono::milliseconds(200));
  events.clear();
  source.poll(events);

  Spread spread;
  int serial = 0;
  for (auto _ : state) {
    const std::string packet = spaceball_motion_packet(serial++);
    const auto sent = Clock::now();
    if (write(pty.master_fd(), packet.data(), packet.size()) !=
            static_cast<ssize_t>(packet.size()) ||
        !wait_for_motion(source, events)) {
      state.SkipWithError("a motion packet did not come through");
      return;
    }
    const auto latency = Clock::now() - sent;
    state.SetIterationTime(std::chrono::duration<double>(latency).count());
    spread.add(latency);
  }
  spread.report(state);
}
BENCHMARK(BM_SerialSource)->UseManualTime()->Iterations(kIterations)->Unit(benchmark::kMicrosecond);

// Stands in for spacenavd: a socket at $SPNAV_SOCKET that accepts libspnav's connection,
// leaves its protocol request unanswered (so libspnav speaks protocol 0, as with spacenavd
// before 1.0) and writes motion events in spacenavd's format: eight int32, type 0 = motion.
class FakeSpacenavd {
 public:
  FakeSpacenavd() {
    path_ = std::filesystem::temp_directory_path() /
            ("ballmouse-bench-spnav-" + std::to_string(getpid()) + ".sock");
    std::filesystem::remove(path_);
    listener_ = socket(AF_UNIX, SOCK_STREAM, 0);
    sockaddr_un address{};
    address.sun_family = AF_UNIX;
    path_.string().copy(address.sun_path, sizeof address.sun_path - 1);
    bind(listener_, reinterpret_cast<const sockaddr*>(&address), sizeof address);
    listen(listener_, 4);
    setenv("SPNAV_SOCKET", path_.c_str(), 1);
    acceptor_ = std::thread([this] {
      for (;;) {
        const int client = accept(listener_, nullptr, nullptr);
        if (client < 0) return;
        if (client_ >= 0) close(client_);
        client_ = client;
      }
    });
  }
  ~FakeSpacenavd() {
    shutdown(listener_, SHUT_RDWR);
    close(listener_);
    acceptor_.join();
    if (client_ >= 0) close(client_);
    std::filesystem::remove(path_);
  }

  bool send_motion(int x) {
    const std::int32_t event[8] = {0, x, 0, 0, 0, 0, 0, 16};
    return client_ >= 0 && write(client_, event, sizeof event) == sizeof event;
  }

 private:
  std::filesystem::path path_;
  int listener_ = -1;
  std::atomic<int> client_{-1};
  std::thread acceptor_;
};

void BM_SpacenavSource(benchmark::State& state) {
  FakeSpacenavd daemon;
  input::SpacenavSource source;
  std::vector<InputEvent> events;
  source.wait(events, std::chrono::milliseconds(500));

  Spread spread;
  int x = 1;
  for (auto _ : state) {
    const auto sent = Clock::now();
    if (!daemon.send_motion(x++) || !wait_for_motion(source, events)) {
      state.SkipWithError("a motion event did not come through");
      return;
    }
    const auto latency = Clock::now() - sent;
    state.SetIterationTime(std::chrono::duration<double>(latency).count());
    spread.add(latency);
  }
  spread.report(state);
}
BENCHMARK(BM_SpacenavSource)
    ->UseManualTime()
    ->Iterations(kIterations)
    ->Unit(benchmark::kMicrosecond);

// How late a replayed event comes out after its recorded time.
void BM_ReplaySource(benchmark::State& state) {
  Spread spread;
  std::vector<InputEvent> events;
  for (auto _ : state) {
    std::vector<input::RecordedEvent> recording(1);
    recording[0].offset = std::chrono::milliseconds(1);
    recording[0].event.kind = InputEvent::Kind::motion;
    input::ReplaySource replay(recording, "one event");
    events.clear();
    while (events.empty())
      replay.wait(events, std::chrono::milliseconds(100));
    const auto lateness = Clock::now() - events[0].time;
    state.SetIterationTime(std::chrono::duration<double>(lateness).count());
    spread.add(lateness);
  }
  spread.report(state);
}
BENCHMARK(BM_ReplaySource)->UseManualTime()->Iterations(kIterations)->Unit(benchmark::kMicrosecond);

// The mapping with every option on, as every source's events go through it.
void BM_InputMapper(benchmark::State& state) {
  input::InputMapping mapping;
  mapping.axes[1].source = 2;
  mapping.axes[1].invert = true;
  mapping.dead_zone = 10;
  mapping.sensitivity = 1.5;
  mapping.lock = input::MotionLock::rotation;
  mapping.dominant_axis = true;
  mapping.smoothing = 0.3;
  input::InputMapper mapper(mapping);
  InputEvent event;
  event.kind = InputEvent::Kind::motion;
  std::int16_t value = 1;
  for (auto _ : state) {
    event.axes = {value, static_cast<std::int16_t>(-value), 300, 40, -50, 60};
    mapper.apply(event);
    benchmark::DoNotOptimize(event.axes);
    value = static_cast<std::int16_t>(value % 2000 + 1);
  }
}
BENCHMARK(BM_InputMapper);

}  // namespace

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
