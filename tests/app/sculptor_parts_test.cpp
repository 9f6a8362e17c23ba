// The sculptor's parts that need no window: mouse navigation moves the object as the user
// drags, the view keeps a button pressed in it until it is released, a replay keeps the log's
// pace, the recovery file brings a document back exactly and keeps only work, the restore offer
// comes before the first-run help, and a device's keys past 32 reach their bindings.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <sstream>

#include "host/app/device_events.h"
#include "host/app/document.h"
#include "host/app/first_run.h"
#include "host/app/recovery_autosave.h"
#include "host/app/recovery_store.h"
#include "host/app/replay_driver.h"
#include "host/app/view_pointer.h"
#include "host/sculpt/transform_chain.h"

namespace ballmouse::app {
namespace {

using sculpt::MouseButton;

template <typename Input>
sculpt::SessionEvent event(Input input) {
  return {std::nullopt, std::move(input)};
}

sculpt::SessionEvent command(const std::string& name, nlohmann::json arguments) {
  return event(sculpt::CommandEvent{name, std::move(arguments)});
}

Document sphere() {
  Document document;
  document.apply(event(sculpt::ViewportEvent{800, 600}));
  document.apply(command("primitive", {{"shape", "icosphere"}, {"level", 2}}));
  return document;
}

// Where a model point appears in the window.
glm::dvec2 on_screen(const sculpt::Session& session, const glm::dvec3& point) {
  const sculpt::TransformChain& chain = session.chain();
  return sculpt::project_to_window(chain.model_to_clip(), chain.viewport, point).position;
}

WindowInput cursor(double x, double y) {
  WindowInput input;
  input.cursor = {x, y};
  return input;
}

WindowInput button(WindowInput::Kind kind, MouseButton which) {
  WindowInput input;
  input.kind = kind;
  input.button = which;
  return input;
}

// Where the interface takes the mouse, for ViewPointer::route.
bool nowhere(glm::dvec2) {
  return false;
}
bool everywhere(glm::dvec2) {
  return true;
}

// Routes the inputs through the pointer and applies what comes out.
void drag(Document& document, ViewPointer& pointer, MouseButton which, glm::dvec2 from,
          glm::dvec2 to) {
  std::vector<sculpt::SessionEvent> events;
  pointer.route(cursor(from.x, from.y), nowhere, document.session(), events);
  pointer.route(button(WindowInput::Kind::press, which), nowhere, document.session(), events);
  for (const sculpt::SessionEvent& e : events)
    document.apply(e);
  for (int step = 1; step <= 4; ++step) {
    events.clear();
    const glm::dvec2 at = from + (to - from) * (step / 4.0);
    pointer.route(cursor(at.x, at.y), nowhere, document.session(), events);
    for (const sculpt::SessionEvent& e : events)
      document.apply(e);
  }
  events.clear();
  pointer.route(button(WindowInput::Kind::release, which), nowhere, document.session(), events);
  for (const sculpt::SessionEvent& e : events)
    document.apply(e);
}

TEST(MouseNavigation, LeftDragToTheRightTurnsTheFrontToTheRight) {
  Document document = sphere();
  ViewPointer pointer;
  const glm::dvec2 front_before = on_screen(document.session(), {0.0, 0.0, 1.0});
  drag(document, pointer, MouseButton::left, {400, 300}, {480, 300});
  const glm::dvec2 front_after = on_screen(document.session(), {0.0, 0.0, 1.0});
  EXPECT_GT(front_after.x, front_before.x + 20.0);
  EXPECT_NEAR(front_after.y, front_before.y, 1.0);
}

TEST(MouseNavigation, MiddleDragMovesTheCentreWithTheCursorInAnyTool) {
  Document document = sphere();
  document.apply(command("tool", {{"tool", "select"}}));
  ViewPointer pointer;
  const glm::dvec2 before = on_screen(document.session(), {0.0, 0.0, 0.0});
  drag(document, pointer, MouseButton::middle, {400, 300}, {460, 260});
  const glm::dvec2 after = on_screen(document.session(), {0.0, 0.0, 0.0});
  EXPECT_NEAR(after.x - before.x, 60.0, 3.0);
  EXPECT_NEAR(after.y - before.y, -40.0, 3.0);
}

TEST(MouseNavigation, WheelAwayBringsTheObjectNearer) {
  Document document = sphere();
  ViewPointer pointer;
  const glm::dvec2 edge_before = on_screen(document.session(), {1.0, 0.0, 0.0});
  std::vector<sculpt::SessionEvent> events;
  WindowInput wheel;
  wheel.kind = WindowInput::Kind::scroll;
  wheel.scroll = 2.0;
  pointer.route(wheel, nowhere, document.session(), events);
  for (const sculpt::SessionEvent& e : events)
    document.apply(e);
  EXPECT_GT(on_screen(document.session(), {1.0, 0.0, 0.0}).x, edge_before.x + 10.0);
}

TEST(ViewPointer, APressGoesWhereItHappensWhenThePointerArrivesWithIt) {
  Document document = sphere();
  ViewPointer pointer;
  const auto panel_on_the_left = [](glm::dvec2 at) { return at.x < 100.0; };
  std::vector<sculpt::SessionEvent> events;
  // The pointer comes from the view onto the panel and presses there, in one poll.
  pointer.route(cursor(400, 300), panel_on_the_left, document.session(), events);
  events.clear();
  pointer.route(cursor(50, 300), panel_on_the_left, document.session(), events);
  pointer.route(button(WindowInput::Kind::press, MouseButton::left), panel_on_the_left,
                document.session(), events);
  pointer.route(button(WindowInput::Kind::release, MouseButton::left), panel_on_the_left,
                document.session(), events);
  EXPECT_TRUE(events.empty()) << "a press on the panel reached the view";
  // And back into the view: the press there is the view's.
  pointer.route(cursor(400, 300), panel_on_the_left, document.session(), events);
  pointer.route(button(WindowInput::Kind::press, MouseButton::left), panel_on_the_left,
                document.session(), events);
  ASSERT_EQ(events.size(), 1u);  // the session already has the pointer there
  EXPECT_TRUE(std::holds_alternative<sculpt::PressEvent>(events[0].input));
}

TEST(ViewPointer, TheInterfaceGetsThePointerButAViewDragEndsInTheView) {
  Document document = sphere();
  ViewPointer pointer;
  std::vector<sculpt::SessionEvent> events;
  pointer.route(cursor(10, 10), everywhere, document.session(), events);
  pointer.route(button(WindowInput::Kind::press, MouseButton::left), everywhere, document.session(),
                events);
  EXPECT_TRUE(events.empty()) << "the interface wanted the mouse";

  pointer.route(button(WindowInput::Kind::release, MouseButton::left), everywhere,
                document.session(), events);
  pointer.route(cursor(400, 300), nowhere, document.session(), events);
  pointer.route(button(WindowInput::Kind::press, MouseButton::left), nowhere, document.session(),
                events);
  pointer.route(cursor(20, 20), everywhere, document.session(), events);
  pointer.route(button(WindowInput::Kind::release, MouseButton::left), everywhere,
                document.session(), events);
  ASSERT_FALSE(events.empty());
  EXPECT_TRUE(std::holds_alternative<sculpt::ReleaseEvent>(events.back().input));
  EXPECT_TRUE(std::holds_alternative<sculpt::PressEvent>(events[1].input));
}

TEST(DeviceEvents, AnEnterpriseKeyAbove32FiresItsBinding) {
  Document document = sphere();
  document.apply(command("bind-button", {{"button", 175}, {"action", "rotation-lock"}}));
  DeviceStatus status;
  input::InputEvent keys;
  keys.kind = input::InputEvent::Kind::buttons;
  keys.buttons.set(1).set(175);
  std::vector<sculpt::SessionEvent> events;
  MotionClock clock;
  route_device_event(keys, status, clock, events);
  EXPECT_TRUE(status.buttons.test(175));
  EXPECT_TRUE(status.buttons_seen.test(175));
  ASSERT_EQ(events.size(), 1u);
  for (const sculpt::SessionEvent& session_event : events)
    document.apply(session_event);
  EXPECT_TRUE(document.session().motion_settings().rotation_locked);
  // The event goes into a session log with the key, and reads back the same.
  EXPECT_EQ(sculpt::format_session_event(events[0]),
            R"({"ev":"buttons","mask":1,"pressed":[1,175]})");
}

input::InputEvent motion_at(double seconds, std::optional<std::chrono::nanoseconds> period = {}) {
  input::InputEvent motion;
  motion.kind = input::InputEvent::Kind::motion;
  motion.axes = {0, 0, 0, 0, 25, 0};
  motion.time = input::Clock::time_point(
      std::chrono::duration_cast<input::Clock::duration>(std::chrono::duration<double>(seconds)));
  motion.period = period;
  return motion;
}

TEST(DeviceEvents, EachMotionCarriesItsPeriodTheDevicesWhereItMeasuresOne) {
  DeviceStatus status;
  MotionClock clock;
  std::vector<sculpt::SessionEvent> events;
  route_device_event(motion_at(100.0), status, clock, events);
  route_device_event(motion_at(100.25), status, clock, events);  // a Magellan: arrivals
  route_device_event(motion_at(101.75, std::chrono::microseconds(1'499'937)), status, clock,
                     events);  // a Spaceball: its own clock
  // Longer than the Spaceball's field holds: the arrivals again.
  route_device_event(motion_at(106.75, std::chrono::milliseconds(4095)), status, clock, events);
  ASSERT_EQ(events.size(), 4u);
  const auto period = [&](size_t i) {
    return std::get<sculpt::MotionEvent>(events[i].input).period;
  };
  EXPECT_EQ(period(0), 0.0);  // nothing was held before the first
  EXPECT_NEAR(*period(1), 0.25, 1e-9);
  EXPECT_EQ(period(2), 1.499937);
  EXPECT_NEAR(*period(3), 5.0, 1e-9);
  // Frames advance from the latest packet on.
  const input::Clock::time_point last = motion_at(106.75).time;
  EXPECT_NEAR(clock.advance(last + std::chrono::milliseconds(16)), 0.016, 1e-9);
  EXPECT_NEAR(clock.advance(last + std::chrono::milliseconds(40)), 0.024, 1e-9);
  EXPECT_EQ(clock.advance(last + std::chrono::milliseconds(40)), 0.0);
  clock.reset();
  EXPECT_EQ(clock.advance(last + std::chrono::seconds(1)), 0.0);
}

TEST(DeviceEvents, ALostDeviceStopsWhatItHeld) {
  DeviceStatus status;
  MotionClock clock;
  std::vector<sculpt::SessionEvent> events;
  route_device_event(motion_at(10.0), status, clock, events);
  input::InputEvent gone = motion_at(10.5);
  gone.kind = input::InputEvent::Kind::disconnected;
  route_device_event(gone, status, clock, events);
  ASSERT_EQ(events.size(), 2u);
  const auto& rest = std::get<sculpt::MotionEvent>(events[1].input);
  EXPECT_EQ(rest.axes, (std::array<int16_t, 6>{}));
  EXPECT_NEAR(*rest.period, 0.5, 1e-9);
}

TEST(ReplayDriver, AtPaceEachEventWaitsForItsTime) {
  std::istringstream text(
      "{\"t\":5.0,\"ev\":\"cmd\",\"name\":\"primitive\",\"shape\":\"cube\"}\n"
      "{\"t\":6.5,\"ev\":\"cmd\",\"name\":\"tool\",\"tool\":\"select\"}\n");
  ReplayLog log;
  std::string error;
  ASSERT_TRUE(read_replay_log(text, "log", {}, log, error)) << error;
  Document document = sphere();
  ReplayDriver driver;
  const auto start = ReplayDriver::Clock::now();
  driver.start(std::move(log), true, document, start);
  EXPECT_TRUE(document.history().empty()) << "a replay starts from an empty session";

  driver.play(document, start, std::chrono::milliseconds(10));
  EXPECT_EQ(document.history().size(), 1u);
  driver.play(document, start + std::chrono::milliseconds(1400), std::chrono::milliseconds(10));
  EXPECT_EQ(document.history().size(), 1u);
  EXPECT_EQ(driver.next_due(), start + std::chrono::milliseconds(1500));
  driver.play(document, start + std::chrono::milliseconds(1500), std::chrono::milliseconds(10));
  EXPECT_EQ(document.session().tool(), sculpt::Tool::select);
  EXPECT_FALSE(driver.active());
}

TEST(ReplayDriver, ABadLineIsReportedWithItsNumberBeforeAnythingPlays) {
  std::istringstream text("{\"ev\":\"cmd\",\"name\":\"primitive\",\"shape\":\"cube\"}\n\n{oops\n");
  ReplayLog log;
  std::string error;
  EXPECT_FALSE(read_replay_log(text, "session.jsonl", {}, log, error));
  EXPECT_EQ(error.rfind("session.jsonl:3: ", 0), 0u) << error;
}

class RecoveryStoreTest : public ::testing::Test {
 protected:
  void SetUp() override {
    folder_ = std::filesystem::temp_directory_path() /
              ("sculptor_recovery_test_" + std::to_string(::getpid()));
    std::filesystem::remove_all(folder_);
  }
  void TearDown() override { std::filesystem::remove_all(folder_); }
  // Writes the work as a sculptor that is then killed leaves it.
  void save_and_kill(const Document& work) {
    RecoveryStore store;
    std::string error;
    ASSERT_TRUE(store.open(folder_, error)) << error;
    ASSERT_EQ(store.save(work), "");
  }
  // Restores the work into restored, as the next start does; the notices it gave.
  std::vector<std::string> restore_into(Document& restored) {
    RecoveryStore store;
    std::string error;
    EXPECT_TRUE(store.open(folder_, error)) << error;
    std::vector<std::string> notices;
    EXPECT_EQ(store.restore(restored, notices), "");
    return notices;
  }
  std::filesystem::path folder_;
};

TEST_F(RecoveryStoreTest, RestoresTheDocumentWithItsView) {
  Document work = sphere();
  work.apply(event(sculpt::MotionEvent{{0, 0, 0, 300, 900, 0}, std::nullopt}));
  work.apply(command("deform", {{"apex", 3}, {"offset", {0.0, 0.2, 0.1}}}));
  save_and_kill(work);
  RecoveryStore store;
  std::string error;
  ASSERT_TRUE(store.open(folder_, error)) << error;
  ASSERT_TRUE(store.has_work());
  Document restored;
  std::vector<std::string> notices;
  ASSERT_EQ(store.restore(restored, notices), "");
  EXPECT_TRUE(notices.empty());
  EXPECT_EQ(restored.session().mesh_arrays().points, work.session().mesh_arrays().points);
  EXPECT_EQ(restored.session().chain().node, work.session().chain().node);
  store.remove();
  EXPECT_FALSE(store.has_work());
}

TEST_F(RecoveryStoreTest, WorkSavedDuringADragComesBackWithTheDragEnded) {
  Document work = sphere();
  work.apply(command("tool", {{"tool", "deform"}}));
  work.apply(event(sculpt::MouseEvent{400.0, 300.0}));
  work.apply(event(sculpt::PressEvent{MouseButton::left}));
  work.apply(event(sculpt::MouseEvent{400.0, 280.0}));
  ASSERT_TRUE(work.session().pressed(MouseButton::left));
  ASSERT_NE(work.session().deformation(), nullptr);
  save_and_kill(work);  // the journal ends inside the drag
  Document restored;
  EXPECT_EQ(restore_into(restored),
            std::vector<std::string>{"the work was saved during a drag: the drag is ended"});
  EXPECT_FALSE(restored.session().pressed(MouseButton::left));
  // The pull so far is kept, and moving the mouse pulls no further.
  ASSERT_NE(restored.session().deformation(), nullptr);
  const std::vector<sculpt::Point> pulled = restored.session().mesh_arrays().points;
  EXPECT_EQ(pulled, work.session().mesh_arrays().points);
  restored.apply(event(sculpt::MouseEvent{400.0, 200.0}));
  EXPECT_EQ(restored.session().mesh_arrays().points, pulled);
}

TEST_F(RecoveryStoreTest, WorkSavedDuringAPushComesBackWithTheObjectAtRest) {
  Document work = sphere();
  work.apply(command("deform", {{"apex", 3}, {"offset", {0.0, 0.2, 0.1}}}));
  work.apply(event(sculpt::MotionEvent{{0, 0, 0, 0, 400, 0}, 0.0}));
  work.apply(event(sculpt::AdvanceEvent{0.25}));
  save_and_kill(work);  // the journal ends with the device's values held
  Document restored;
  EXPECT_EQ(restore_into(restored),
            std::vector<std::string>{
                "the work was saved while the device was pushed: the push is ended"});
  EXPECT_EQ(restored.session().held_motion(), (std::array<int16_t, 6>{}));
  // The object stands where the push left it, and time turns it no further.
  const glm::dmat4 turned = restored.session().chain().node;
  EXPECT_EQ(turned, work.session().chain().node);
  restored.apply(event(sculpt::AdvanceEvent{0.5}));
  EXPECT_EQ(restored.session().chain().node, turned);
}

TEST_F(RecoveryStoreTest, ASecondSculptorLeavesTheFolderAlone) {
  RecoveryStore first;
  RecoveryStore second;
  std::string error;
  ASSERT_TRUE(first.open(folder_, error)) << error;
  EXPECT_FALSE(second.open(folder_, error));
  EXPECT_NE(error.find("another ballmouse-sculpt"), std::string::npos) << error;
}

// Only work is kept: looking around (the window's size, the device turning the view) writes no
// recovery file, so a crash after it offers nothing back; a selection is work.
TEST_F(RecoveryStoreTest, LookingAroundLeavesNothingToRestore) {
  RecoveryStore store;
  std::string error;
  ASSERT_TRUE(store.open(folder_, error)) << error;
  Document document = sphere();
  RecoveryAutosave autosave(store, document.work_revision());
  const uint64_t revision = document.revision();
  document.apply(event(sculpt::ViewportEvent{640, 480}));
  document.apply(event(sculpt::MotionEvent{{0, 0, 0, 300, 900, 0}, std::nullopt}));
  document.apply(command("tool", {{"tool", "select"}}));
  EXPECT_GT(document.revision(), revision);
  const auto now = RecoveryAutosave::Clock::now();
  EXPECT_EQ(autosave.update(document, now), "");
  EXPECT_EQ(autosave.next_due(), RecoveryAutosave::Clock::time_point::max());
  EXPECT_EQ(autosave.update(document, now + std::chrono::seconds(10)), "");
  EXPECT_FALSE(store.has_work());

  document.apply(command("select", {{"vertices", {1}}}));
  EXPECT_EQ(autosave.update(document, now), "");
  EXPECT_EQ(autosave.update(document, now + RecoveryAutosave::kDelay), "");
  EXPECT_TRUE(store.has_work());
}

// The restore offer and the first-run help never stack: the offer first, the help after it.
TEST_F(RecoveryStoreTest, TheRestoreOfferComesFirstAndTheHelpWaitsForIt) {
  EXPECT_EQ(startup_dialog(true, true), StartupDialog::restore_offer);
  EXPECT_EQ(startup_dialog(true, false), StartupDialog::restore_offer);
  EXPECT_EQ(startup_dialog(false, true), StartupDialog::help);
  EXPECT_EQ(startup_dialog(false, false), StartupDialog::none);
  // The help counts as shown only once it was.
  EXPECT_FALSE(help_shown_before(folder_));
  mark_help_shown(folder_);
  EXPECT_TRUE(help_shown_before(folder_));
}

}  // namespace
}  // namespace ballmouse::app
