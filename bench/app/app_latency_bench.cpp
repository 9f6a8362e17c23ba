// Input latency of the sculptor: a fake 6-DOF device (a replayed recording on the input thread,
// each event stamped when it comes out) sends motion at 100 Hz for a few seconds while the
// sculptor runs its normal loop; every event's arrival-to-swap time is reported as p50 and p99.
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <thread>
#include <vector>

#include "host/app/sculptor_app.h"
#include "host/input/replay_source.h"

namespace {

using ballmouse::input::Clock;

constexpr int kEvents = 400;
constexpr auto kPeriod = std::chrono::milliseconds(10);

std::vector<ballmouse::input::RecordedEvent> steady_turning() {
  std::vector<ballmouse::input::RecordedEvent> events;
  ballmouse::input::RecordedEvent connected;
  connected.event.kind = ballmouse::input::InputEvent::Kind::connected;
  connected.event.device = "benchmark device";
  events.push_back(connected);
  for (int i = 1; i <= kEvents; ++i) {
    ballmouse::input::RecordedEvent motion;
    motion.offset = i * kPeriod;
    motion.event.kind = ballmouse::input::InputEvent::Kind::motion;
    motion.event.axes = {0, 0, 0, 0, 40, 0};
    events.push_back(motion);
  }
  return events;
}

double percentile(std::vector<double> values, double fraction) {
  std::sort(values.begin(), values.end());
  const auto index = static_cast<size_t>(fraction * static_cast<double>(values.size() - 1));
  return values[index];
}

}  // namespace

int main(int argc, char** argv) {
  // The benchmark runs interactively; its state (help shown, recovery file) goes to a scratch
  // folder, not the user's.
  char scratch[] = "/tmp/app_latency_bench.XXXXXX";
  if (mkdtemp(scratch) == nullptr) return 1;
  setenv("XDG_STATE_HOME", scratch, 1);

  ballmouse::app::SculptorOptions options;
  options.size = {argc > 1 ? std::atoi(argv[1]) : 1280, argc > 2 ? std::atoi(argv[2]) : 720};
  ballmouse::app::SculptorApp app(
      options,
      std::make_unique<ballmouse::input::ReplaySource>(steady_turning(), "benchmark device"), true);
  std::thread stopper([&app] {
    std::this_thread::sleep_for(kEvents * kPeriod + std::chrono::seconds(2));
    app.request_quit();
  });
  const int status = app.run();
  stopper.join();
  std::filesystem::remove_all(scratch);

  const std::vector<double>& latencies = app.timing().latency_samples();
  if (status != 0 || latencies.empty()) {
    std::fprintf(stderr, "app_latency_bench: no latencies measured (exit %d)\n", status);
    return 1;
  }
  std::printf("%zu of %d motion events shown, %dx%d window\n", latencies.size(), kEvents,
              options.size.width, options.size.height);
  std::printf("arrival to swap: p50 %.2f ms, p99 %.2f ms, max %.2f ms\n",
              percentile(latencies, 0.5), percentile(latencies, 0.99),
              *std::max_element(latencies.begin(), latencies.end()));
  std::printf("shown by the first frame to start after their arrival: %zu of %zu\n",
              latencies.size() - app.timing().late_events(), latencies.size());
  std::printf("frame time (last second's average): %.2f ms\n",
              app.timing().stats().frame_ms_average);
  return 0;
}
