// The bundled demo (host/app/demo/penguin.jsonl, played by ballmouse-sculpt --demo): it shows
// the method at work, both hands at a watchable pace, and replays without a refusal into a
// penguin-like figure, the same every time, through the library and through the program.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <functional>
#include <memory>
#include <optional>
#include <set>
#include <sstream>

#include "host/sculpt/replay_session.h"
#include "tests/sculpt/sculpt_test_support.h"

namespace ballmouse::sculpt {
namespace {

// tests/sculpt/data -> the repository root.
const std::filesystem::path kDemo =
    std::filesystem::path(BALLMOUSE_SCULPT_TEST_DATA).parent_path().parent_path().parent_path() /
    "host" / "app" / "demo" / "penguin.jsonl";

std::vector<SessionEvent> demo_events() {
  std::ifstream log(kDemo);
  EXPECT_TRUE(log) << kDemo;
  std::vector<SessionEvent> events;
  std::string line;
  while (std::getline(log, line)) {
    SessionEvent event;
    EXPECT_EQ(parse_session_event(line, event), "") << line;
    events.push_back(std::move(event));
  }
  return events;
}

struct Replayed {
  ReplayResult result;
  std::string messages;
};

Replayed replay_demo(Session& session) {
  std::ifstream log(kDemo);
  std::ostringstream messages;
  Replayed replayed{replay_session(log, kDemo.filename().string(), session, messages), ""};
  replayed.messages = messages.str();
  return replayed;
}

template <typename T>
bool is(const SessionEvent& event) {
  return std::holds_alternative<T>(event.input);
}

const CommandEvent* command(const SessionEvent& event) {
  return std::get_if<CommandEvent>(&event.input);
}

TEST(Demo, ReplaysWithoutARefusalOrANotice) {
  Session session(kDemo.parent_path());
  const Replayed replayed = replay_demo(session);
  ASSERT_TRUE(replayed.result.ok) << replayed.result.error;
  EXPECT_EQ(replayed.result.events, demo_events().size());
  EXPECT_EQ(replayed.messages, "");
  EXPECT_EQ(session.deformation(), nullptr) << "every deformation is committed";
}

TEST(Demo, StartsFromASphereInAFixedViewport) {
  const std::vector<SessionEvent> events = demo_events();
  ASSERT_GE(events.size(), 2u);
  const auto* viewport = std::get_if<ViewportEvent>(&events[0].input);
  ASSERT_NE(viewport, nullptr);
  EXPECT_EQ(viewport->width, 1280);
  EXPECT_EQ(viewport->height, 720);
  const CommandEvent* primitive = command(events[1]);
  ASSERT_NE(primitive, nullptr);
  EXPECT_EQ(primitive->name, "primitive");
  const std::string shape = primitive->arguments.value("shape", "");
  EXPECT_TRUE(shape == "icosphere" || shape == "uvsphere") << shape;
}

TEST(Demo, PlaysInRealTimeAtAWatchablePace) {
  const std::vector<SessionEvent> events = demo_events();
  double last = 0.0;
  for (const SessionEvent& event : events) {
    ASSERT_TRUE(event.time.has_value()) << format_session_event(event);
    EXPECT_GE(*event.time, last) << format_session_event(event);
    last = *event.time;
  }
  EXPECT_GE(last, 30.0);
  EXPECT_LE(last, 60.0);

  // Turns and drags are smooth: within a movement (events less than 0.2 s apart) the ball is
  // sampled at 30 Hz or faster and turns at most a few degrees per event, and the mouse moves
  // at most a few tens of pixels per event.
  const double gain = MotionSettings{}.rotation_gain;
  std::optional<double> last_motion;
  std::optional<MouseEvent> last_mouse;
  size_t motions = 0;
  for (const SessionEvent& event : events) {
    if (const auto* motion = std::get_if<MotionEvent>(&event.input)) {
      ++motions;
      if (last_motion && *event.time - *last_motion < 0.2) {
        EXPECT_LE(*event.time - *last_motion, 1.0 / 30.0 + 1e-9) << format_session_event(event);
      }
      last_motion = *event.time;
      const double angle = gain * std::hypot(static_cast<double>(motion->axes[3]),
                                             static_cast<double>(motion->axes[4]),
                                             static_cast<double>(motion->axes[5]));
      EXPECT_LE(glm::degrees(angle), 5.0) << format_session_event(event);
    } else if (const auto* mouse = std::get_if<MouseEvent>(&event.input)) {
      EXPECT_TRUE(mouse->x >= 0.0 && mouse->x <= 1280.0 && mouse->y >= 0.0 && mouse->y <= 720.0)
          << "the cursor stays in the window: " << format_session_event(event);
      if (last_mouse) {
        EXPECT_LE(std::hypot(mouse->x - last_mouse->x, mouse->y - last_mouse->y), 40.0)
            << format_session_event(event);
      }
      last_mouse = *mouse;
    }
  }
  EXPECT_GE(motions, 300u);
}

TEST(Demo, ShowsBothHandsAndTheToolsOfTheMethod) {
  const std::vector<SessionEvent> events = demo_events();
  std::set<std::string> tools;
  std::set<std::string> falloffs;
  bool mirrored = false;
  std::string tool = "navigate";
  bool held = false;
  size_t motions_while_sweeping = 0;
  size_t longest_drag = 0;
  size_t drag = 0;
  for (const SessionEvent& event : events) {
    if (const CommandEvent* cmd = command(event)) {
      if (cmd->name == "tool") {
        tool = cmd->arguments.at("tool").get<std::string>();
        tools.insert(tool);
      }
      if (cmd->name == "falloff") falloffs.insert(cmd->arguments.at("falloff").get<std::string>());
      if (cmd->name == "mirror") mirrored |= cmd->arguments.value("axis", "") == "x";
      EXPECT_NE(cmd->name, "deform") << "deformations are pinched with the mouse";
    } else if (is<PressEvent>(event)) {
      held = true;
      drag = 0;
    } else if (is<ReleaseEvent>(event)) {
      held = false;
      if (tool == "deform") longest_drag = std::max(longest_drag, drag);
    } else if (is<MotionEvent>(event) && held && tool == "select") {
      ++motions_while_sweeping;
    } else if (is<MouseEvent>(event) && held) {
      ++drag;
    }
  }
  EXPECT_TRUE(tools.count("select") && tools.count("deform"));
  EXPECT_GE(falloffs.size(), 2u);
  EXPECT_TRUE(mirrored);
  // One hand turns the object while the other holds a sweep: the back is selected too.
  EXPECT_GE(motions_while_sweeping, 60u);
  EXPECT_GE(longest_drag, 20u);
}

// The figure as the tests see it: model y is up, +z is where it faces, x across.
struct Figure {
  std::vector<glm::dvec3> points;
  glm::dvec3 low{0.0};
  glm::dvec3 high{0.0};

  double height() const { return high.y - low.y; }
  double height_fraction(const glm::dvec3& p) const { return (p.y - low.y) / height(); }

  const glm::dvec3& most(const std::function<double(const glm::dvec3&)>& score) const {
    return *std::max_element(points.begin(), points.end(),
                             [&](const auto& a, const auto& b) { return score(a) < score(b); });
  }
  // The largest value among the points farther than `away` from p.
  double most_away_from(const glm::dvec3& p, double away,
                        const std::function<double(const glm::dvec3&)>& value) const {
    double best = -1e9;
    for (const glm::dvec3& q : points)
      if (glm::distance(p, q) > away) best = std::max(best, value(q));
    return best;
  }
};

Figure figure_of(const Mesh& mesh) {
  Figure figure;
  for (const auto v : mesh.vertices()) {
    const Point& p = mesh.point(v);
    figure.points.emplace_back(p[0], p[1], p[2]);
  }
  figure.low = figure.high = figure.points.front();
  for (const glm::dvec3& p : figure.points) {
    figure.low = glm::min(figure.low, p);
    figure.high = glm::max(figure.high, p);
  }
  return figure;
}

// The demo replayed once for all the tests of the figure.
class DemoFigure : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    session_ = std::make_unique<Session>(kDemo.parent_path());
    const Replayed replayed = replay_demo(*session_);
    ASSERT_TRUE(replayed.result.ok) << replayed.result.error;
    figure_ = std::make_unique<Figure>(figure_of(session_->mesh()));
  }
  static void TearDownTestSuite() {
    figure_.reset();
    session_.reset();
  }
  static inline std::unique_ptr<Session> session_;
  static inline std::unique_ptr<Figure> figure_;
};

TEST_F(DemoFigure, IsOneClosedValidSurface) {
  const Mesh& mesh = session_->mesh();
  EXPECT_TRUE(testing::mesh_is_valid(mesh));
  for (const auto halfedge : mesh.halfedges())
    ASSERT_FALSE(mesh.is_boundary(halfedge)) << "halfedge " << halfedge.idx();
  Session sphere;
  testing::apply_lines(sphere, {format_session_event(demo_events()[1])});
  EXPECT_EQ(mesh.n_vertices(), sphere.mesh().n_vertices());
  EXPECT_EQ(mesh.n_faces(), sphere.mesh().n_faces());
  EXPECT_NE(testing::snapshot(mesh), testing::snapshot(sphere.mesh()));
}

TEST_F(DemoFigure, EndsWhollyInView) {
  const TransformChain& chain = session_->chain();
  for (const glm::dvec3& p : figure_->points) {
    const WindowPoint shown = project_to_window(chain.model_to_clip(), chain.viewport, p);
    ASSERT_TRUE(shown.position.x > 0.0 && shown.position.x < chain.viewport.width &&
                shown.position.y > 0.0 && shown.position.y < chain.viewport.height && shown.w > 0.0)
        << p.x << ", " << p.y << ", " << p.z;
  }
}

TEST_F(DemoFigure, IsTallerThanWide) {
  const Figure& f = *figure_;
  EXPECT_GT(f.height() / (f.high.x - f.low.x), 1.15);
  EXPECT_GT(f.height() / (f.high.z - f.low.z), 1.15);
}

TEST_F(DemoFigure, HasAPointedBeakHighUpAtTheFront) {
  const Figure& f = *figure_;
  const glm::dvec3& tip = f.most([](const glm::dvec3& p) { return p.z; });
  EXPECT_GT(f.height_fraction(tip), 0.65);
  EXPECT_NEAR(tip.x, 0.0, 1e-3) << "on the symmetry plane";
  const double body_front = f.most_away_from(tip, 0.4, [](const glm::dvec3& p) { return p.z; });
  EXPECT_GT(tip.z - body_front, 0.2);
}

TEST_F(DemoFigure, HasTwoMirroredFlippersAtMidHeight) {
  const Figure& f = *figure_;
  const glm::dvec3& right = f.most([](const glm::dvec3& p) { return p.x; });
  const glm::dvec3& left = f.most([](const glm::dvec3& p) { return -p.x; });
  EXPECT_GT(right.x, 1.2) << "out of the sphere of radius 1";
  EXPECT_NEAR(right.x, -left.x, 1e-3);
  EXPECT_NEAR(right.y, left.y, 1e-3);
  EXPECT_NEAR(right.z, left.z, 1e-3);
  EXPECT_GT(f.height_fraction(right), 0.3);
  EXPECT_LT(f.height_fraction(right), 0.6);
}

TEST_F(DemoFigure, StandsOnTwoMirroredFeetAtTheBottomFront) {
  const Figure& f = *figure_;
  const double bottom = f.low.y + 0.1 * f.height();
  auto front_most = [&](const std::function<bool(const glm::dvec3&)>& where) {
    return f.most([&](const glm::dvec3& p) { return p.y < bottom && where(p) ? p.z : -1e9; });
  };
  const glm::dvec3 right = front_most([](const glm::dvec3& p) { return p.x > 0.1; });
  const glm::dvec3 left = front_most([](const glm::dvec3& p) { return p.x < -0.1; });
  const glm::dvec3 middle = front_most([](const glm::dvec3& p) { return std::abs(p.x) <= 0.1; });
  EXPECT_GT(right.x, 0.2);
  EXPECT_NEAR(right.x, -left.x, 1e-3);
  EXPECT_NEAR(right.z, left.z, 1e-3);
  EXPECT_GT(right.z - middle.z, 0.08) << "the toes stand out in front of the bottom";
  const glm::dvec3& lowest = f.most([](const glm::dvec3& p) { return -p.y; });
  EXPECT_GT(std::abs(lowest.x), 0.2) << "the figure stands on its feet";
  EXPECT_GT(lowest.z, 0.3);
}

TEST_F(DemoFigure, HasAShortTailLowAtTheBack) {
  const Figure& f = *figure_;
  const glm::dvec3& tail = f.most([](const glm::dvec3& p) { return -p.z; });
  EXPECT_LT(f.height_fraction(tail), 0.35);
  EXPECT_NEAR(tail.x, 0.0, 1e-3);
  const double body_back = -f.most_away_from(tail, 0.4, [](const glm::dvec3& p) { return -p.z; });
  EXPECT_LT(tail.z - body_back, -0.1);
}

TEST(Demo, ReplaysToTheSameBitsEveryTime) {
  Session first(kDemo.parent_path());
  Session second(kDemo.parent_path());
  ASSERT_TRUE(replay_demo(first).result.ok);
  ASSERT_TRUE(replay_demo(second).result.ok);
  EXPECT_EQ(testing::snapshot(first.mesh()), testing::snapshot(second.mesh()));
}

TEST(Demo, TheProgramReplaysAndSavesItHeadless) {
  const testing::TempDir dir;
  const std::string command = std::string(BALLMOUSE_SCULPT_PROGRAM) + " --headless --replay " +
                              kDemo.string() + " --save " + (dir / "penguin.ply").string() + " > " +
                              (dir / "stdout").string() + " 2> " + (dir / "stderr").string();
  const int status = std::system(command.c_str());
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 0);
  EXPECT_EQ(testing::read_file(dir / "stderr"), "");
  Session session(kDemo.parent_path());
  ASSERT_TRUE(replay_demo(session).result.ok);
  EXPECT_EQ(testing::read_file(dir / "stdout"),
            "replayed " + std::to_string(demo_events().size()) +
                " events: " + std::to_string(session.mesh().n_vertices()) + " vertices, " +
                std::to_string(session.mesh().n_faces()) + " faces\n");
  ASSERT_EQ(session.save(dir / "library.ply", SaveOptions{}).kind, ApplyResult::Kind::done);
  EXPECT_EQ(testing::read_file(dir / "penguin.ply"), testing::read_file(dir / "library.ply"));
}

}  // namespace
}  // namespace ballmouse::sculpt
