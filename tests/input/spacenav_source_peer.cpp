// The spacenavd client source against a real spacenavd that reads the emulated Spaceball 4000 FLX
// on a pty (docs/testing.md §7): the motion and buttons the script plays must arrive, spacenavd
// not running and spacenavd going away must be reported, and the source must connect again.
//
// spacenavd binds the fixed /run/spnav.sock, so CTest runs this program through
// run_in_private_run.sh: a private mount namespace with a tmpfs over /run.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <functional>
#include <memory>

#include "host/emulator/emulated_port.h"
#include "host/input/spacenav_source.h"
#include "input/input_event_checks.h"

extern char** environ;

namespace ballmouse::input {
namespace {

namespace fs = std::filesystem;
using emulator::EmulatedPort;
using test::Axes;
using test::button_masks;
using test::collect_until;

const fs::path kSocket = "/run/spnav.sock";

fs::path scratch_folder() {
  return fs::temp_directory_path() / ("ballmouse-spnav-" + std::to_string(getpid()));
}

fs::path scratch(const std::string& name) {
  fs::create_directories(scratch_folder());
  return scratch_folder() / name;
}

class RemoveScratch : public testing::Environment {
 public:
  void TearDown() override {
    std::error_code ignored;
    fs::remove_all(scratch_folder(), ignored);
  }
};
const testing::Environment* const remove_scratch =
    testing::AddGlobalTestEnvironment(new RemoveScratch);

// spacenavd in the foreground, started from / as docs/testing.md §7.1 requires, serving `device`.
class Spacenavd {
 public:
  explicit Spacenavd(const fs::path& device) {
    const fs::path config = scratch("spnavrc");
    std::ofstream(config) << "serial = " << device.string() << "\n";
    const std::string config_text = config.string();
    const std::string log_text = scratch("spacenavd.log").string();
    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    posix_spawn_file_actions_addchdir_np(&actions, "/");
    posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, "/dev/null", O_WRONLY, 0);
    posix_spawn_file_actions_addopen(&actions, STDERR_FILENO, "/dev/null", O_WRONLY, 0);
    const char* argv[] = {"spacenavd",      "-d",   "-v", "-c", config_text.c_str(), "-l",
                          log_text.c_str(), nullptr};
    started_ =
        posix_spawnp(&pid_, "spacenavd", &actions, nullptr, const_cast<char**>(argv), environ) == 0;
    posix_spawn_file_actions_destroy(&actions);
    for (int i = 0; started_ && i < 100 && !fs::exists(kSocket); ++i) {
      std::this_thread::sleep_for(std::chrono::milliseconds(50));
    }
  }
  ~Spacenavd() { stop(); }

  bool listening() const { return started_ && fs::exists(kSocket); }
  void stop() {
    if (!started_) return;
    kill(pid_, SIGTERM);
    waitpid(pid_, nullptr, 0);
    started_ = false;
  }

 private:
  pid_t pid_ = -1;
  bool started_ = false;
};

// Distinct successive non-zero states: spacenavd may pass on a different number of identical
// packets, never other values.
std::vector<Axes> motion_states(const std::vector<InputEvent>& events) {
  std::vector<Axes> states;
  for (const InputEvent& event : events) {
    if (event.kind != InputEvent::Kind::motion || event.axes == Axes{}) continue;
    if (states.empty() || states.back() != event.axes) states.push_back(event.axes);
  }
  return states;
}

std::size_t count(const std::vector<InputEvent>& events, InputEvent::Kind kind) {
  std::size_t found = 0;
  for (const InputEvent& event : events)
    found += event.kind == kind;
  return found;
}

class SpacenavSourceAgainstSpacenavd : public testing::Test {
 protected:
  void SetUp() override {
    unsetenv("SPNAV_SOCKET");
    ASSERT_FALSE(fs::exists(kSocket))
        << "/run is not private: run through tests/input/run_in_private_run.sh";
  }
};

TEST_F(SpacenavSourceAgainstSpacenavd, ReportsThatSpacenavdIsNotRunning) {
  SpacenavSource source;
  const auto events = collect_until(
      source, [](const auto&) { return false; }, std::chrono::seconds(2));
  ASSERT_EQ(events.size(), 1u) << "retried every second, reported once";
  EXPECT_EQ(events[0].kind, InputEvent::Kind::error);
  EXPECT_EQ(events[0].message,
            "cannot connect to spacenavd at /var/run/spnav.sock: No such file or directory (is "
            "spacenavd running?); trying again every second");
}

TEST_F(SpacenavSourceAgainstSpacenavd, DeliversTheBallsMotionAndButtonsAndSurvivesARestart) {
  // Wire order is the canonical frame for a Spaceball, and spacenavd passes it through.
  const fs::path link = scratch("ttyEMU");
  EmulatedPort port("4000flx",
                    "{\"t\":5.0,\"axes\":[100,-200,300,40,-50,60]}\n"
                    "{\"t\":5.5,\"axes\":[0,0,0,0,0,0]}\n"
                    "{\"t\":6.0,\"buttons\":1}\n"
                    "{\"t\":6.4,\"buttons\":0}\n"
                    "{\"t\":6.8,\"buttons\":2}\n"
                    "{\"t\":7.2,\"buttons\":0}\n"
                    "{\"t\":7.6,\"axes\":[-8000,8000,-300,1600,-1600,500]}\n"
                    "{\"t\":8.0,\"axes\":[0,0,0,0,0,0]}\n",
                    link);
  auto daemon = std::make_unique<Spacenavd>(link);
  ASSERT_TRUE(daemon->listening()) << "spacenavd did not start (is it installed?)";

  SpacenavSource source;
  const std::vector<Axes> expected_motion = {{100, -200, 300, 40, -50, 60},
                                             {-8000, 8000, -300, 1600, -1600, 500}};
  const auto events = collect_until(
      source,
      [&](const auto& seen) {
        return motion_states(seen).size() >= expected_motion.size() &&
               button_masks(seen).size() >= 4;
      },
      std::chrono::seconds(15));
  ASSERT_FALSE(events.empty());
  EXPECT_EQ(events[0].kind, InputEvent::Kind::connected);
  EXPECT_EQ(events[0].message, "connected to spacenavd at /var/run/spnav.sock");
  EXPECT_TRUE(events[0].device.ends_with("spacenavd")) << events[0].device;
  EXPECT_EQ(motion_states(events), expected_motion);
  EXPECT_EQ(button_masks(events), (std::vector<std::uint32_t>{1, 0, 2, 0}));

  daemon->stop();
  const auto gone = collect_until(
      source, [](const auto& seen) { return count(seen, InputEvent::Kind::disconnected) > 0; },
      std::chrono::seconds(3));
  ASSERT_EQ(count(gone, InputEvent::Kind::disconnected), 1u);
  EXPECT_EQ(gone.back().message, "spacenavd closed the connection");

  daemon = std::make_unique<Spacenavd>(link);
  ASSERT_TRUE(daemon->listening());
  const auto back = collect_until(
      source, [](const auto& seen) { return count(seen, InputEvent::Kind::connected) > 0; },
      std::chrono::seconds(5));
  EXPECT_EQ(count(back, InputEvent::Kind::connected), 1u) << "connected again by itself";
}

TEST_F(SpacenavSourceAgainstSpacenavd, OnlyOneConnectionPerProcess) {
  SpacenavSource first;
  EXPECT_THROW(SpacenavSource second, std::logic_error);
}

}  // namespace
}  // namespace ballmouse::input
