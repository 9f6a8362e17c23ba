// The HID source against the real bridge firmware running in simavr, through the test-only
// hidapi (tests/firmware/sim_hidapi): what an emulated controller sends on the serial line must
// come out of the source as the protocol decoder's motion and buttons for those same bytes,
// mapped through the bridge's documented axis scale and button table (bridge_mapping.h;
// docs/bridge.md §4, §4.1) and back to the canonical frame by the host's rule
// (docs/hid-devices.md §2.8). Motion may differ by one count: the bridge's keep-alive
// (docs/bridge.md §5). Unplugging, replugging and the settings report are checked the same way.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cstdlib>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "host/emulator/device.h"
#include "host/input/hid_bridge.h"
#include "host/input/hid_enumeration.h"
#include "host/input/hid_hidapi_backend.h"
#include "host/input/hid_source.h"
#include "protocol/bridge_mapping.h"
#include "protocol/magellan_decoder.h"
#include "protocol/spaceball_decoder.h"
#include "protocol/spaceorb_decoder.h"
#include "tests/firmware/sim_hidapi/hidsim.h"

namespace ballmouse::input {
namespace {

using Axes = std::array<std::int16_t, kAxisCount>;
using emulator::kMillisecond;
using emulator::kSecond;

// The bridge has found and initialised the device well before this (bridge_test.h
// ready_within); the script acts after it.
constexpr emulator::Micros kScriptStart = 11 * kSecond;
constexpr emulator::Micros kScriptEnd = kScriptStart + 1600 * kMillisecond;

struct Timed {
  sim::Cycles at;
  Axes axes{};
  std::uint32_t buttons = 0;
};

sim::Cycles cycles(emulator::Micros micros) {
  return static_cast<sim::Cycles>(micros) * sim::kCyclesPerMicrosecond;
}

sim::Cycles simulated_now() {
  sim::Cycles now = 0;
  hidsim::with_bridge([&now](sim::SimulatedBridge& bridge) { now = bridge.board().now(); });
  return now;
}

// Wire values at fractions of each family's native end (docs/protocols.md §1.9, §2.3, §3.4).
std::array<std::int16_t, kAxisCount> raw_motion(Family family, std::array<double, kAxisCount> f) {
  std::array<std::int16_t, kAxisCount> raw{};
  for (int axis = 0; axis < kAxisCount; ++axis) {
    double end = 508;
    if (family == Family::spaceball) end = axis < 3 ? 8000 : 1600;
    if (family == Family::magellan) end = 400;
    raw[axis] = static_cast<std::int16_t>(f[axis] * end);
  }
  return raw;
}

std::vector<emulator::ScriptStep> script_for(Family family) {
  std::vector<emulator::ScriptStep> steps(5);
  steps[0].at = kScriptStart;
  steps[0].raw = raw_motion(family, {0.5, -0.4, 0.3, 0.6, -0.5, 0.2});
  steps[1].at = kScriptStart + 400 * kMillisecond;
  steps[1].buttons = 0x0001;
  steps[2].at = kScriptStart + 600 * kMillisecond;
  steps[2].raw = raw_motion(family, {-0.2, 0.7, -0.6, 0.0, 0.4, -0.3});
  steps[3].at = kScriptStart + 900 * kMillisecond;
  steps[3].raw = std::array<std::int16_t, kAxisCount>{};
  steps[4].at = kScriptStart + 1000 * kMillisecond;
  steps[4].buttons = 0x0000;
  return steps;
}

// What the bridge should make of the device's bytes, as the host sees it: the decoder's events,
// the bridge's mapping to HID (default settings), the host's rule back to canonical.
struct Expected {
  std::vector<Timed> motion;
  std::vector<Timed> buttons;
};

template <typename Decoder>
Expected expected_from(const std::string& bytes, const std::vector<sim::Cycles>& times,
                       Family family) {
  Decoder decoder;
  Expected expected;
  Model model = Model::unknown;
  const BridgeSettings settings = default_bridge_settings();
  for (std::size_t i = 0; i < bytes.size(); ++i) {
    EventBuffer events;
    decoder.feed(static_cast<std::uint8_t>(bytes[i]), events);
    for (std::uint8_t e = 0; e < events.count; ++e) {
      const Event& event = events.events[e];
      if (event.type == EventType::device && event.device.model != Model::unknown) {
        model = event.device.model;
      } else if (event.type == EventType::motion) {
        std::int16_t hid[kAxisCount];
        map_motion(settings, family, event.axes, hid);
        Timed sample{times[i]};
        apply_axis_map(kUsbAxisMap, hid, sample.axes.data());
        expected.motion.push_back(sample);
      } else if (event.type == EventType::buttons) {
        expected.buttons.push_back(
            Timed{times[i], {}, map_buttons(settings.personality, model, event.mask)});
      }
    }
  }
  return expected;
}

bool within_one(std::int16_t a, std::int16_t b) {
  return std::abs(a - b) <= 1;
}

bool half_within_one(const Axes& a, const Axes& b, int first) {
  for (int axis = first; axis < first + 3; ++axis) {
    if (!within_one(a[axis], b[axis])) return false;
  }
  return true;
}

using HidSourceBridgeTest = testing::TestWithParam<std::string_view>;

TEST_P(HidSourceBridgeTest, SerialMotionAndButtonsComeOutOfTheHidSource) {
  const std::string_view model = GetParam();
  const Family family = emulator::make_device(model)->family();
  hidsim::Config config;
  config.device_model = std::string(model);
  config.script = script_for(family);
  hidsim::configure(config);

  // The descriptor comes through the seam a hidraw node's sysfs copy would use.
  std::unique_ptr<HidBackend> backend = make_hidapi_backend(
      [](const HidDeviceEntry& entry) { return hidsim::report_descriptor(entry.path); });
  // Power-up and the device's detection happen before the source opens the bridge.
  hidsim::advance(kScriptStart - 2 * kSecond);
  HidSourceOptions options;
  options.motion_timeout = std::chrono::hours(1);  // simulated time is not the wall clock's
  HidSource source(std::move(backend), nullptr, options);

  std::vector<Timed> motion;
  std::vector<Timed> buttons;
  std::uint32_t mask = 0;
  bool connected = false;
  while (simulated_now() < cycles(kScriptEnd)) {
    std::vector<InputEvent> events;
    source.wait(events, std::chrono::milliseconds(20));
    const sim::Cycles now = simulated_now();
    for (const InputEvent& event : events) {
      if (event.kind == InputEvent::Kind::connected) {
        connected = true;
        EXPECT_NE(event.message.find("(ballmouse bridge)"), std::string::npos) << event.message;
        EXPECT_NE(event.message.find("split layout from the descriptor"), std::string::npos)
            << event.message;
      }
      EXPECT_NE(event.kind, InputEvent::Kind::disconnected) << event.message;
      if (event.kind == InputEvent::Kind::motion) motion.push_back(Timed{now, event.axes});
      if (event.kind == InputEvent::Kind::buttons) {
        // A serial device's buttons, through the bridge: all of them within the 32-bit mask.
        EXPECT_FALSE(event.buttons.beyond_mask());
        buttons.push_back(Timed{now, {}, event.buttons.low_mask()});
        mask = event.buttons.low_mask();
      }
    }
  }
  ASSERT_TRUE(connected);

  std::string bytes;
  std::vector<sim::Cycles> times;
  hidsim::with_bridge([&](sim::SimulatedBridge& bridge) {
    bytes = bridge.serial().device_output();
    times = bridge.serial().device_output_times();
  });
  Expected expected;
  if (family == Family::spaceball) expected = expected_from<SpaceballDecoder>(bytes, times, family);
  if (family == Family::magellan) expected = expected_from<MagellanDecoder>(bytes, times, family);
  if (family == Family::spaceorb) expected = expected_from<SpaceOrbDecoder>(bytes, times, family);

  // Only what the script did counts: before it, the device was being detected.
  const auto scripted = [](const Timed& sample) { return sample.at >= cycles(kScriptStart); };
  std::erase_if(expected.motion, [&](const Timed& sample) { return !scripted(sample); });
  std::erase_if(expected.buttons, [&](const Timed& sample) { return !scripted(sample); });
  std::erase_if(motion, [&](const Timed& sample) { return !scripted(sample); });
  std::erase_if(buttons, [&](const Timed& sample) { return !scripted(sample); });
  ASSERT_GE(expected.motion.size(), 3u);
  ASSERT_FALSE(motion.empty());

  // Every state the decoder produced reaches the host, both halves at once, after it.
  for (const Timed& state : expected.motion) {
    const bool reached = std::any_of(motion.begin(), motion.end(), [&](const Timed& got) {
      return got.at >= state.at && half_within_one(got.axes, state.axes, 0) &&
             half_within_one(got.axes, state.axes, 3);
    });
    EXPECT_TRUE(reached) << "never saw " << testing::PrintToString(state.axes);
  }
  // And nothing else: each half of every sample is one the decoder produced (or rest).
  std::vector<Timed> states = expected.motion;
  states.push_back(Timed{0, {}});
  for (const Timed& got : motion) {
    for (const int half : {0, 3}) {
      const bool known = std::any_of(states.begin(), states.end(), [&](const Timed& state) {
        return half_within_one(got.axes, state.axes, half);
      });
      EXPECT_TRUE(known) << "unexpected " << testing::PrintToString(got.axes);
    }
  }
  EXPECT_EQ(motion.back().axes, Axes{});

  // Buttons: the same changes, in the same order, as the bridge's table maps them.
  std::vector<std::uint32_t> expected_masks;
  for (const Timed& change : expected.buttons) {
    if (expected_masks.empty() || expected_masks.back() != change.buttons) {
      expected_masks.push_back(change.buttons);
    }
  }
  std::vector<std::uint32_t> masks;
  for (const Timed& change : buttons)
    masks.push_back(change.buttons);
  EXPECT_EQ(masks, expected_masks);
  EXPECT_EQ(mask, 0u);
}

TEST(HidSourceBridge, UnplugAndReplugOfTheBridgeAreFollowed) {
  hidsim::Config config;
  config.device_model = "";
  hidsim::configure(config);
  HidSource source(make_hidapi_backend([](const HidDeviceEntry& entry) {
                     return hidsim::report_descriptor(entry.path);
                   }),
                   nullptr, HidSourceOptions{});
  const auto wait_for = [&source](InputEvent::Kind kind) {
    for (int round = 0; round < 200; ++round) {
      std::vector<InputEvent> events;
      source.wait(events, std::chrono::milliseconds(20));
      for (const InputEvent& event : events) {
        if (event.kind == kind) return event;
      }
    }
    return InputEvent{};
  };
  EXPECT_EQ(wait_for(InputEvent::Kind::connected).device, "256f:c631 sim:0");
  hidsim::unplug();
  EXPECT_EQ(wait_for(InputEvent::Kind::disconnected).device, "256f:c631 sim:0");
  hidsim::plug();
  const InputEvent back = wait_for(InputEvent::Kind::connected);
  EXPECT_EQ(back.kind, InputEvent::Kind::connected);
  EXPECT_NE(back.device.find("256f:c631 sim:"), std::string::npos) << back.device;
}

TEST(HidSourceBridge, SettingsGoThroughFeatureReport42) {
  hidsim::Config config;
  config.device_model = "";
  hidsim::configure(config);
  const std::unique_ptr<HidBackend> backend = make_hidapi_backend();
  const std::vector<HidDeviceEntry> all = backend->enumerate();
  const std::vector<HidDeviceEntry> bridges = find_bridges(select_6dof_devices(all));
  ASSERT_EQ(bridges.size(), 1u);
  HidOpenResult opened = backend->open(bridges[0].path);
  ASSERT_TRUE(opened.device) << opened.message;

  BridgeSettings settings{};
  std::string error;
  ASSERT_TRUE(read_bridge_settings(*opened.device, settings, error)) << error;
  EXPECT_EQ(settings.dead_zone, default_bridge_settings().dead_zone);
  settings.dead_zone = 30;
  settings.sensitivity = 0x0180;
  ASSERT_TRUE(write_bridge_settings(*opened.device, settings, error)) << error;
  BridgeSettings stored{};
  ASSERT_TRUE(read_bridge_settings(*opened.device, stored, error)) << error;
  EXPECT_EQ(stored.dead_zone, 30);
  EXPECT_EQ(stored.sensitivity, 0x0180);
}

INSTANTIATE_TEST_SUITE_P(Families, HidSourceBridgeTest,
                         testing::Values("4000flx", "magellan", "spaceorb"),
                         [](const testing::TestParamInfo<std::string_view>& model) {
                           return std::string(model.param);
                         });

}  // namespace
}  // namespace ballmouse::input
