// Every step a user takes while sculpting, timed as the session applies it (the figure that
// --timings writes), on an icosphere with the vertices within a reach of one vertex selected:
// begin (apex chosen, weights computed, the first offset drawn), each further update, commit,
// cancel, undo, redo, a sweep-selection step, a pick (a click of the pivot tool: the picked
// point becomes the centre of rotation) and a centre-of-rotation change by command;
// begin-update-commit is one whole deformation. Prints min, median and max of each step's wall
// time and the median of the CPU time its threads took.
// "memory" runs ten deformations of the whole mesh, each committed, in a process of its own and
// prints its peak resident memory and what the undo history holds.
//
//   cmake --build build --target sculpt_step_bench
//   build/bench/sculpt_step_bench [--vertices N]... [--reach R] [--step NAME]... [--repeat K]
//
// --vertices: about N vertices (an icosphere has 10 f^2 + 2; default 100000 and 1000000);
// --reach: the selection, as a fraction of the sphere's diameter around the deformed region's
// centre (default 1: everything); --step: only these (default all); --repeat: samples per step.
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <ctime>
#include <fstream>
#include <map>
#include <string>
#include <vector>

#include "host/sculpt/reuse_freed_memory.h"
#include "host/sculpt/session.h"

namespace ballmouse::sculpt {
namespace {

constexpr const char* kSteps[] = {"begin", "update", "commit", "cancel", "undo",
                                  "redo",  "sweep",  "pick",   "pivot",  "begin-update-commit"};
constexpr int kUpdatesPerDeformation = 10;

struct Options {
  std::vector<size_t> vertices;
  double reach = 1.0;
  std::vector<std::string> steps;
  int repeat = 0;  // 0: 15 below 500k vertices, else 7
};

// Wall-clock milliseconds, and the CPU milliseconds of all the process's threads together: on a
// machine others are busy on, the wall clock also counts the waits for a core.
struct Took {
  double wall = 0.0;
  double cpu = 0.0;
  Took& operator+=(const Took& other) {
    wall += other.wall;
    cpu += other.cpu;
    return *this;
  }
};
using Samples = std::map<std::string, std::vector<Took>>;  // by step

double cpu_ms() {
  timespec now{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &now);
  return static_cast<double>(now.tv_sec) * 1e3 + static_cast<double>(now.tv_nsec) / 1e6;
}

void run(Session& session, const SessionEvent& event) {
  const ApplyResult result = session.apply(event);
  if (result.kind != ApplyResult::Kind::done) {
    std::fprintf(stderr, "sculpt_step_bench: %s\n", result.message.c_str());
    std::exit(1);
  }
}

Took timed(Session& session, const SessionEvent& event) {
  const auto start = std::chrono::steady_clock::now();
  const double cpu_start = cpu_ms();
  run(session, event);
  return {
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count(),
      cpu_ms() - cpu_start};
}

SessionEvent command(const std::string& name, nlohmann::json arguments = nlohmann::json::object()) {
  return {std::nullopt, CommandEvent{name, std::move(arguments)}};
}

SessionEvent deform(uint32_t apex, double amount) {
  return command("deform", {{"apex", apex}, {"offset", {amount, 0.5 * amount, -0.25 * amount}}});
}

int frequency_for(size_t vertices) {
  return std::max(
      1, static_cast<int>(std::lround(std::sqrt(static_cast<double>(vertices - 2) / 10.0))));
}

// The sphere with the vertices within reach (of its diameter) of vertex 0 selected; returns
// them, ascending.
std::vector<uint32_t> make_document(Session& session, size_t vertices, double reach) {
  run(session, {std::nullopt, ViewportEvent{1280, 720}});
  run(session,
      command("primitive", {{"shape", "icosphere"}, {"frequency", frequency_for(vertices)}}));
  run(session, command("falloff", {{"falloff", "smooth"}}));
  const Point* points = session.mesh().points();
  std::vector<uint32_t> region;
  for (uint32_t v = 0; v < session.mesh().n_vertices(); ++v)
    if ((points[v] - points[0]).norm() <= 2.0 * reach) region.push_back(v);
  run(session, command("select", {{"vertices", region}}));
  return region;
}

void measure_steps(Session& session, const std::vector<uint32_t>& region, int repeat,
                   Samples& samples) {
  auto apex = [&](int k) { return region[(static_cast<size_t>(k) * 7919u) % region.size()]; };
  run(session, command("tool", {{"tool", "pivot"}}));
  for (int k = 0; k < repeat; ++k) {
    Took whole = timed(session, deform(apex(k), 0.01));
    samples["begin"].push_back(whole);
    for (int u = 1; u <= kUpdatesPerDeformation; ++u) {
      const Took update = timed(session, deform(apex(k), 0.01 + 0.002 * u));
      samples["update"].push_back(update);
      whole += update;
    }
    const Took commit = timed(session, command("commit"));
    samples["commit"].push_back(commit);
    samples["begin-update-commit"].push_back(whole += commit);
    // A click of the pivot tool without a drag centres the rotation on the picked point.
    Took click = timed(session, {std::nullopt, PressEvent{MouseButton::left}});
    samples["pick"].push_back(click +=
                              timed(session, {std::nullopt, ReleaseEvent{MouseButton::left}}));
    samples["pivot"].push_back(timed(session, command("pivot", {{"point", {0.1 * k, 0.0, 0.0}}})));
  }
  for (int k = 0; k < repeat; ++k) {
    run(session, deform(apex(repeat + k), 0.01));
    samples["cancel"].push_back(timed(session, command("cancel")));
  }
  for (int k = 0; k < repeat; ++k)
    samples["undo"].push_back(timed(session, command("undo")));
  for (int k = 0; k < repeat; ++k)
    samples["redo"].push_back(timed(session, command("redo")));
  // Last, since it changes the selection: from nothing selected, the select tool's button
  // held, the cursor moving 3 pixels at a time along a circle on the sphere.
  run(session, command("tool", {{"tool", "select"}}));
  run(session, command("select-none"));
  run(session, {std::nullopt, MouseEvent{790.0, 360.0}});
  run(session, {std::nullopt, PressEvent{MouseButton::left}});
  for (int k = 1; k <= 4 * repeat; ++k) {
    const double angle = 0.02 * k;
    samples["sweep"].push_back(timed(
        session, {std::nullopt,
                  MouseEvent{640.0 + 150.0 * std::cos(angle), 360.0 + 150.0 * std::sin(angle)}}));
  }
  run(session, {std::nullopt, ReleaseEvent{MouseButton::left}});
}

bool wanted(const Options& options, const std::string& step) {
  return options.steps.empty() ||
         std::find(options.steps.begin(), options.steps.end(), step) != options.steps.end();
}

void print(size_t vertices, double reach, const std::string& step, std::vector<Took> took) {
  auto median = [&](auto of) {
    std::sort(took.begin(), took.end(),
              [&](const Took& a, const Took& b) { return of(a) < of(b); });
    return of(took[took.size() / 2]);
  };
  const double cpu = median([](const Took& t) { return t.cpu; });
  const double wall = median([](const Took& t) { return t.wall; });
  std::printf(
      "%9zu vertices  reach %.2f  %-20s min %8.2f  median %8.2f  max %8.2f ms"
      "  (cpu median %7.2f ms, %zu samples)\n",
      vertices, reach, step.c_str(), took.front().wall, wall, took.back().wall, cpu, took.size());
}

long peak_resident_kib() {
  std::ifstream status("/proc/self/status");
  std::string line;
  while (std::getline(status, line))
    if (line.rfind("VmHWM:", 0) == 0) return std::stol(line.substr(6));
  return -1;
}

// In a process of its own, so that the peak is this scenario's alone.
void measure_memory(size_t vertices) {
  Session session;
  const std::vector<uint32_t> region = make_document(session, vertices, 1.0);
  for (uint32_t k = 0; k < 10; ++k) {
    run(session, deform(region[(k * 7919u) % region.size()], 0.01));
    run(session, command("commit"));
  }
  std::printf(
      "%9zu vertices  memory: peak resident %.0f MB with %zu undo steps of %zu vertices "
      "holding %.0f MB\n",
      session.mesh().n_vertices(), static_cast<double>(peak_resident_kib()) / 1024.0,
      session.history().undo_count(), region.size(),
      static_cast<double>(session.history().bytes()) / 1e6);
}

void measure_memory_apart(size_t vertices) {
  std::fflush(stdout);
  const pid_t child = fork();
  if (child == 0) {
    const std::string count = std::to_string(vertices);
    execl("/proc/self/exe", "sculpt_step_bench", "--vertices", count.c_str(), "--step", "memory",
          nullptr);
    _exit(127);
  }
  int status = 0;
  waitpid(child, &status, 0);
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) {
    std::fprintf(stderr, "sculpt_step_bench: the memory run failed\n");
    std::exit(1);
  }
}

Options parse(int argc, char** argv) {
  Options options;
  for (int i = 1; i < argc; ++i) {
    const std::string name = argv[i];
    if (i + 1 >= argc) {
      std::fprintf(stderr, "sculpt_step_bench: %s needs a value\n", name.c_str());
      std::exit(2);
    }
    const std::string value = argv[++i];
    if (name == "--vertices") {
      options.vertices.push_back(std::stoul(value));
    } else if (name == "--reach") {
      options.reach = std::stod(value);
    } else if (name == "--step") {
      if (value != "memory" &&
          std::find(std::begin(kSteps), std::end(kSteps), value) == std::end(kSteps)) {
        std::fprintf(stderr, "sculpt_step_bench: no step '%s'\n", value.c_str());
        std::exit(2);
      }
      options.steps.push_back(value);
    } else if (name == "--repeat") {
      options.repeat = std::stoi(value);
    } else {
      std::fprintf(stderr, "sculpt_step_bench: unknown option %s\n", name.c_str());
      std::exit(2);
    }
  }
  if (options.vertices.empty()) options.vertices = {100000, 1000000};
  return options;
}

}  // namespace
}  // namespace ballmouse::sculpt

int main(int argc, char** argv) {
  using namespace ballmouse::sculpt;
  reuse_freed_memory();  // as ballmouse-sculpt does
  const Options options = parse(argc, argv);
  const bool only_memory = options.steps == std::vector<std::string>{"memory"};
  for (const size_t vertices : options.vertices) {
    if (only_memory) {
      measure_memory(vertices);
      continue;
    }
    Session session;
    const std::vector<uint32_t> region = make_document(session, vertices, options.reach);
    const int repeat = options.repeat > 0 ? options.repeat : (vertices < 500000 ? 15 : 7);
    Samples samples;
    measure_steps(session, region, repeat, samples);
    for (const char* step : kSteps)
      if (wanted(options, step))
        print(session.mesh().n_vertices(), options.reach, step, samples[step]);
    if (wanted(options, "memory")) measure_memory_apart(vertices);
  }
  return 0;
}
