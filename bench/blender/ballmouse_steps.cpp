// Our half of scripts/bench-vs-blender.sh: the same steps blender_steps.py times inside Blender,
// timed around the step only, through the session a user drives (commands, as a replay sends
// them). Each line printed is "STEP MIN MEDIAN MAX COUNT CPU": wall-clock milliseconds, the
// vertices moved or the triangles read or written, and the median of the process's CPU time in
// milliseconds (which a loaded machine stretches less).
//
//   ballmouse_steps deform REACH REPEAT  655,362-vertex icosphere (level 8), smooth falloff, the
//                                        vertices within REACH (a fraction of the surface) of
//                                        the top vertex: begin + update + commit
//   ballmouse_steps make FILE            write the 1M-triangle icosphere (frequency 224)
//   ballmouse_steps import FILE REPEAT   open FILE (.ply, .stl): read, build, adjacency, normals
//   ballmouse_steps export FILE REPEAT   open FILE, then save it REPEAT times beside itself
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "host/sculpt/session.h"
#include "host/sculpt/session_event.h"

namespace ballmouse::sculpt {
namespace {

constexpr int kDeformedLevel = 8;               // Blender's subdivisions=9: 655,362 vertices
constexpr int kMillionTriangleFrequency = 224;  // 1,003,520 triangles

[[noreturn]] void fail(const std::string& message) {
  std::fprintf(stderr, "ballmouse_steps: %s\n", message.c_str());
  std::exit(1);
}

void run(Session& session, const std::string& name, nlohmann::json arguments) {
  const ApplyResult result =
      session.apply({std::nullopt, CommandEvent{name, std::move(arguments)}});
  if (result.kind != ApplyResult::Kind::done) fail("cmd " + name + ": " + result.message);
}

struct Times {
  std::vector<double> wall;  // milliseconds
  std::vector<double> cpu;
};

double median(std::vector<double>& values) {
  std::sort(values.begin(), values.end());
  return values[values.size() / 2];
}

void report(const char* step, Times times, size_t count) {
  const double wall = median(times.wall);
  std::printf("%s %.2f %.2f %.2f %zu %.2f\n", step, times.wall.front(), wall, times.wall.back(),
              count, median(times.cpu));
}

Times time_each(int repeat, const std::function<void(int)>& step) {
  Times times;
  for (int i = 0; i < repeat; ++i) {
    const std::clock_t cpu_start = std::clock();
    const auto start = std::chrono::steady_clock::now();
    step(i);
    const std::chrono::duration<double, std::milli> took = std::chrono::steady_clock::now() - start;
    times.wall.push_back(took.count());
    times.cpu.push_back(1e3 * static_cast<double>(std::clock() - cpu_start) / CLOCKS_PER_SEC);
  }
  return times;
}

// On a sphere of radius r the points within chord distance 2 r sqrt(f) of a point cover the
// fraction f of its surface; Blender's proportional size is that distance.
void deform(double reach, int repeat) {
  Session session;
  run(session, "primitive", {{"shape", "icosphere"}, {"level", kDeformedLevel}});
  run(session, "falloff", {{"falloff", "smooth"}});
  run(session, "tool", {{"tool", "deform"}});
  const Mesh& mesh = session.mesh();
  uint32_t apex = 0;
  for (const auto vertex : mesh.vertices())
    if (mesh.point(vertex)[2] > mesh.point(Mesh::VertexHandle(apex))[2]) apex = vertex.idx();
  const Point top = mesh.point(Mesh::VertexHandle(apex));
  const double size = 2.0 * top.norm() * std::sqrt(reach) * (1.0 + 1e-6);
  nlohmann::json within = nlohmann::json::array();
  for (const auto vertex : mesh.vertices())
    if ((mesh.point(vertex) - top).norm() <= size) within.push_back(vertex.idx());
  const size_t moved = within.size();
  run(session, "select", {{"vertices", std::move(within)}});
  const Times times = time_each(repeat, [&](int i) {
    session.deform(apex, glm::dvec3(0.0, 0.0, i % 2 == 0 ? 0.05 : -0.05));
    session.commit_deformation();
  });
  report(reach >= 1.0 ? "deform-all" : "deform-part", times, moved);
}

void make(const std::filesystem::path& path) {
  Session session;
  run(session, "primitive", {{"shape", "icosphere"}, {"frequency", kMillionTriangleFrequency}});
  run(session, "save", {{"path", path.string()}});
}

void import(const std::filesystem::path& path, int repeat) {
  size_t triangles = 0;
  const Times times = time_each(repeat, [&](int) {
    Session session;
    run(session, "load", {{"path", path.string()}});
    triangles = session.mesh().n_faces();
  });
  report("import", times, triangles);
}

void export_copies(const std::filesystem::path& path, int repeat) {
  Session session;
  run(session, "load", {{"path", path.string()}});
  std::filesystem::path copy = path;
  copy.replace_filename("ours-export-" + path.filename().string());
  const Times times = time_each(repeat, [&](int) {
    run(session, "save", {{"path", copy.string()}});
  });
  report("export", times, session.mesh().n_faces());
}

int number(const char* text, const char* what) {
  char* end = nullptr;
  const long value = std::strtol(text, &end, 10);
  if (*end != '\0' || value < 1 || value > 1000) fail(std::string("bad ") + what + " " + text);
  return static_cast<int>(value);
}

}  // namespace
}  // namespace ballmouse::sculpt

int main(int argc, char** argv) {
  using namespace ballmouse::sculpt;
  const std::string step = argc > 1 ? argv[1] : "";
  if (step == "deform" && argc == 4) {
    char* end = nullptr;
    const double reach = std::strtod(argv[2], &end);
    if (*end != '\0' || !(reach > 0.0 && reach <= 1.0)) fail(std::string("bad reach ") + argv[2]);
    deform(reach, number(argv[3], "repeat"));
  } else if (step == "make" && argc == 3) {
    make(argv[2]);
  } else if (step == "import" && argc == 4) {
    import(argv[2], number(argv[3], "repeat"));
  } else if (step == "export" && argc == 4) {
    export_copies(argv[2], number(argv[3], "repeat"));
  } else {
    fail(
        "usage: ballmouse_steps deform REACH REPEAT | make FILE | import FILE REPEAT | "
        "export FILE REPEAT");
  }
  return 0;
}
