// `ballmouse serve`'s share of the latency (docs/bridge.md §13), and spacenavd's serial path on
// the same line: from the last byte of a Spaceball 4000 FLX motion packet written to the pty that
// the program reads, to serve's UHID_INPUT2 read from the socketpair that stands in for
// /dev/uhid, or to the motion event a libspnav client gets from spacenavd (`serial = PTY`). The
// ball is the emulator's, driven here; each packet's bytes but the last go first, then 2 ms of
// quiet (the program back in poll, as at 9600 baud), then the last byte. The figures include the
// pty's and the socket's wake-ups, which the real paths also have.
//
//   serve_latency_bench [PACKETS]     default 500; min, median, p99 in microseconds
//
// spacenavd binds /run/spnav.sock: scripts/bench.sh runs this in a private /run
// (tests/input/run_in_private_run.sh); without spacenavd on PATH only serve is measured.
#include <poll.h>
#include <pty.h>
#include <sys/socket.h>
#include <termios.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <thread>
#include <vector>

#include <spnav.h>
#include <sys/wait.h>

#include "host/emulator/device.h"
#include "host/serve/server.h"

namespace {

using Clock = std::chrono::steady_clock;
using ballmouse::emulator::Micros;

constexpr std::uint32_t kInput2 = 12;  // linux/uhid.h UHID_INPUT2

Micros micros(Clock::time_point t) {
  return std::chrono::duration_cast<std::chrono::microseconds>(t.time_since_epoch()).count();
}

// Feeds what serve wrote to the ball into the emulated device and writes back what it sends.
void pump(int master, ballmouse::emulator::Device& ball) {
  std::uint8_t buffer[256];
  const ssize_t got = ::read(master, buffer, sizeof buffer);
  for (ssize_t i = 0; i < got; ++i)
    ball.receive(buffer[i], micros(Clock::now()));
  ball.advance(micros(Clock::now()));
  const std::string out = ball.take_output();
  if (!out.empty() && ::write(master, out.data(), out.size()) < 0) std::perror("write");
}

// The next UHID_INPUT2 on the uhid end, waiting at most `timeout_ms`; false if none came.
bool read_input(int uhid, int timeout_ms) {
  std::vector<std::uint8_t> event(8192);
  const auto deadline = Clock::now() + std::chrono::milliseconds(timeout_ms);
  while (Clock::now() < deadline) {
    pollfd fd{uhid, POLLIN, 0};
    if (::poll(&fd, 1, timeout_ms) <= 0) return false;
    const ssize_t got = ::read(uhid, event.data(), event.size());
    std::uint32_t type = 0;
    if (got >= 4) std::copy_n(event.data(), 4, reinterpret_cast<std::uint8_t*>(&type));
    if (type == kInput2) return true;
  }
  return false;
}

// The pty the ball is on, raw, as `ballmouse emulate` makes it.
struct Line {
  int master = -1;
  int slave = -1;
  std::string path;
};

Line open_line() {
  Line line;
  char name[256] = {};
  if (::openpty(&line.master, &line.slave, name, nullptr, nullptr) != 0) std::exit(1);
  termios raw{};
  ::tcgetattr(line.slave, &raw);
  ::cfmakeraw(&raw);
  ::tcsetattr(line.slave, TCSANOW, &raw);
  line.path = name;
  return line;
}

// Answers the program's probing and initialisation for `time`; `drain` takes what it sends.
template <typename Drain>
void warm_up(int master, ballmouse::emulator::Device& ball, std::chrono::milliseconds time,
             Drain&& drain) {
  const auto ready_at = Clock::now() + time;
  while (Clock::now() < ready_at) {
    pollfd fd{master, POLLIN, 0};
    ::poll(&fd, 1, 5);
    if (fd.revents & POLLIN) pump(master, ball);
    ball.advance(micros(Clock::now()));
    const std::string out = ball.take_output();
    if (!out.empty() && ::write(master, out.data(), out.size()) < 0) std::perror("write");
    drain(0);
  }
}

// One motion packet after another; `arrived(timeout_ms)` waits for the program's output.
template <typename Arrived>
std::vector<double> measure(int master, ballmouse::emulator::Device& ball, int packets,
                            Arrived&& arrived) {
  std::vector<double> latencies;
  ballmouse::emulator::PhysicalState state;
  for (int i = 0; i < packets; ++i) {
    // 50 counts a step: a new HID value every packet (23 counts make one), so each packet's
    // report is due at once, not at the next repeat.
    state.raw = {static_cast<std::int16_t>(2000 + 50 * (i % 100)), 0, 0, 0, 0, 0};
    ball.set_state(state, micros(Clock::now()));
    std::string bytes;
    for (int wait = 0; wait < 100 && bytes.find('\r') == std::string::npos; ++wait) {
      std::this_thread::sleep_for(std::chrono::milliseconds(1));
      pollfd fd{master, POLLIN, 0};
      if (::poll(&fd, 1, 0) > 0) pump(master, ball);
      ball.advance(micros(Clock::now()));
      bytes += ball.take_output();
    }
    const std::size_t end = bytes.find('\r');
    if (end == std::string::npos) continue;
    if (::write(master, bytes.data(), end) < 0) std::perror("write");
    while (arrived(2)) {
    }  // what earlier bytes made, and repeats
    const Clock::time_point sent = Clock::now();
    if (::write(master, bytes.data() + end, 1) < 0) std::perror("write");
    if (arrived(100)) {
      latencies.push_back(std::chrono::duration<double, std::micro>(Clock::now() - sent).count());
    }
  }
  return latencies;
}

void report(const char* what, std::vector<double> latencies) {
  if (latencies.empty()) {
    std::printf("%s: nothing came back\n", what);
    return;
  }
  std::sort(latencies.begin(), latencies.end());
  const auto at = [&](double q) {
    return latencies[static_cast<std::size_t>(q * static_cast<double>(latencies.size() - 1))];
  };
  std::printf("%s, %zu packets: min %.0f us, median %.0f us, p99 %.0f us\n", what, latencies.size(),
              latencies.front(), at(0.5), at(0.99));
}

void bench_serve(int packets) {
  Line line = open_line();
  int pair[2];
  if (::socketpair(AF_UNIX, SOCK_SEQPACKET, 0, pair) != 0) std::exit(1);
  const std::filesystem::path settings =
      std::filesystem::temp_directory_path() / ("serve-bench-" + std::to_string(::getpid()));
  ballmouse::serve::ServeOptions options;
  options.port = line.path;
  options.settings_path = settings;
  std::atomic<bool> stop{false};
  std::thread server([&] {
    ballmouse::serve::serve(options, ballmouse::serve::UhidDevice(pair[0]),
                            [&] { return stop.load(); });
  });
  auto ball = ballmouse::emulator::make_device("4000flx");
  ball->power_on(micros(Clock::now()));
  const auto arrived = [&](int timeout_ms) { return read_input(pair[1], timeout_ms); };
  warm_up(line.master, *ball, std::chrono::seconds(4), arrived);
  report("serve: serial byte in -> uhid report", measure(line.master, *ball, packets, arrived));
  stop = true;
  server.join();
  std::filesystem::remove(settings);
  ::close(pair[1]);
  ::close(line.master);
  ::close(line.slave);
}

void bench_spacenavd(int packets) {
  if (std::filesystem::exists("/run/spnav.sock")) {
    std::printf("spacenavd: one runs here already; run this in a private /run\n");
    return;
  }
  Line line = open_line();
  const std::filesystem::path config =
      std::filesystem::temp_directory_path() / ("spnavrc-bench-" + std::to_string(::getpid()));
  std::FILE* file = std::fopen(config.c_str(), "w");
  std::fprintf(file, "serial = %s\n", line.path.c_str());
  std::fclose(file);
  const pid_t daemon = ::fork();
  if (daemon == 0) {
    // It binds the relative run/spnav.sock unless started from / (docs/testing.md §7.1).
    if (::chdir("/") != 0) _exit(127);
    ::execlp("spacenavd", "spacenavd", "-d", "-c", config.c_str(), "-l", "/dev/null",
             static_cast<char*>(nullptr));
    _exit(127);
  }
  auto ball = ballmouse::emulator::make_device("4000flx");
  ball->power_on(micros(Clock::now()));
  bool open = false;
  const auto arrived = [&](int timeout_ms) {
    if (!open) return false;
    pollfd fd{spnav_fd(), POLLIN, 0};
    if (::poll(&fd, 1, timeout_ms) <= 0) return false;
    spnav_event event;
    bool motion = false;
    while (spnav_poll_event(&event) != 0)
      motion |= event.type == SPNAV_EVENT_MOTION;
    return motion;
  };
  // libspnav's connect race (docs/testing.md §6.10): connect while the ball is still.
  const auto socket_by = Clock::now() + std::chrono::seconds(5);
  while (!std::filesystem::exists("/run/spnav.sock") && Clock::now() < socket_by)
    warm_up(line.master, *ball, std::chrono::milliseconds(100), arrived);
  open = spnav_open() != -1;
  warm_up(line.master, *ball, std::chrono::seconds(4), arrived);
  if (open) {
    report("spacenavd: serial byte in -> libspnav client",
           measure(line.master, *ball, packets, arrived));
    spnav_close();
  } else {
    std::printf("spacenavd: no daemon to connect to (run in a private /run)\n");
  }
  ::kill(daemon, SIGTERM);
  ::waitpid(daemon, nullptr, 0);
  std::filesystem::remove(config);
  ::close(line.master);
  ::close(line.slave);
}

}  // namespace

int main(int argc, char** argv) {
  const int packets = argc > 1 ? std::atoi(argv[1]) : 500;
  bench_serve(packets);
  bench_spacenavd(packets);
  return 0;
}
