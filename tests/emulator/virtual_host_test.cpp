// Every emulated model, found by the prober, identified and initialised by the initializer
// (the same code the bridge and the host serial source run), then decoded: the motion and
// buttons the script plays must come out of the decoder.
#include "host/emulator/virtual_host.h"

#include <gtest/gtest.h>

#include <set>
#include <sstream>

#include "host/emulator/script.h"
#include "protocol/names.h"

namespace ballmouse::emulator {
namespace {

struct Session {
  std::vector<Event> events;  // what the host decoded
  std::string host_bytes;     // what the host sent
  bool initialised = false;
  Family family = Family::unknown;
};

Session run_session(const std::string& model, const std::string& script_text, Micros duration,
                    bool compressed = false) {
  auto device = make_device(model);
  EXPECT_NE(device, nullptr) << model;
  std::istringstream script(script_text);
  Player player(*device, parse_script(script, device->family()));
  VirtualHost host(compressed);
  Session session;
  device->power_on(0);
  for (Micros now = 0; now <= duration; now += kMillisecond) {
    player.advance(now);
    device->advance(now);
    const std::string reply = host.exchange(device->take_output(), now);
    session.host_bytes += reply;
    for (const char byte : reply)
      device->receive(static_cast<std::uint8_t>(byte), now);
  }
  session.events = host.events();
  session.initialised = host.initialised();
  session.family = host.family();
  return session;
}

using Axes = std::array<std::int16_t, kAxisCount>;

// The distinct motion states in order, with every all-zero packet kept.
std::vector<Axes> raw_motion(const Session& session) {
  std::vector<Axes> states;
  for (const Event& event : session.events) {
    if (event.type != EventType::motion) continue;
    Axes raw;
    std::copy(event.raw, event.raw + kAxisCount, raw.begin());
    const bool zero = raw == Axes{};
    if (zero || states.empty() || states.back() != raw) states.push_back(raw);
  }
  return states;
}

std::vector<std::uint16_t> button_masks(const Session& session) {
  std::vector<std::uint16_t> masks;
  for (const Event& event : session.events) {
    if (event.type == EventType::buttons && (masks.empty() || masks.back() != event.mask)) {
      masks.push_back(event.mask);
    }
  }
  return masks;
}

Model last_model(const Session& session) {
  Model model = Model::unknown;
  for (const Event& event : session.events) {
    if (event.type == EventType::device) model = event.device.model;
  }
  return model;
}

const char* kScript =
    "{\"t\":7.0,\"raw\":[120,-130,140,-150,160,-170],\"buttons\":1}\n"
    "{\"t\":7.5,\"raw\":[0,0,0,0,0,0],\"buttons\":0}\n"
    "{\"t\":8.0,\"raw\":[-300,0,0,0,0,300]}\n"
    "{\"t\":8.5,\"raw\":[0,0,0,0,0,0]}\n";

struct ModelCase {
  const char* name;
  Family family;
  std::set<Model> models;
  bool compressed;
};

class EveryModel : public testing::TestWithParam<ModelCase> {};

TEST_P(EveryModel, IsFoundInitialisedAndPlaysItsScript) {
  const ModelCase& expected = GetParam();
  const Session session =
      run_session(expected.name, kScript, 9500 * kMillisecond, expected.compressed);
  EXPECT_EQ(session.family, expected.family);
  EXPECT_TRUE(session.initialised);
  EXPECT_TRUE(expected.models.count(last_model(session)))
      << "identified as " << model_name(last_model(session));

  const std::vector<Axes> motion = raw_motion(session);
  // Exactly one zero packet after each release, and the values as played.
  const std::vector<Axes> expected_motion = {
      {120, -130, 140, -150, 160, -170}, {}, {-300, 0, 0, 0, 0, 300}, {}};
  ASSERT_GE(motion.size(), expected_motion.size());
  const std::vector<Axes> tail(motion.end() - static_cast<long>(expected_motion.size()),
                               motion.end());
  EXPECT_EQ(tail, expected_motion);
  const std::vector<std::uint16_t> masks = button_masks(session);
  ASSERT_GE(masks.size(), 2u);
  EXPECT_EQ(masks[masks.size() - 2], 1);
  EXPECT_EQ(masks.back(), 0);
}

INSTANTIATE_TEST_SUITE_P(
    Emulator, EveryModel,
    testing::Values(ModelCase{"4000flx", Family::spaceball, {Model::sb4000flx}, false},
                    ModelCase{"3003", Family::spaceball, {Model::sb3003c}, false},
                    ModelCase{"2003",
                              Family::spaceball,
                              {Model::sb2003, Model::sb2003b, Model::sb2003c},
                              false},
                    ModelCase{"magellan", Family::magellan, {Model::magellan}, false},
                    ModelCase{"magellan-turbo", Family::magellan, {Model::magellan}, true},
                    ModelCase{"spaceball5000", Family::magellan, {Model::spaceball5000}, true},
                    ModelCase{"spaceorb", Family::spaceorb, {Model::spaceorb360}, false}),
    [](const testing::TestParamInfo<ModelCase>& param) {
      std::string model = param.param.name;
      std::erase(model, '-');
      return "m" + model;
    });

TEST(VirtualHost, SelfResetBallIsReinitialisedWithoutAnotherReset) {
  const Session session = run_session("4000flx",
                                      "{\"t\":7.0,\"event\":\"self-reset\"}\n"
                                      "{\"t\":11.0,\"raw\":[500,0,0,0,0,0]}\n"
                                      "{\"t\":11.5,\"raw\":[0,0,0,0,0,0]}\n",
                                      12 * kSecond);
  int resets = 0;
  for (const Event& event : session.events)
    resets += event.type == EventType::reset;
  EXPECT_EQ(resets, 2) << "the reset answering the probe, then the self-reset";
  // docs/protocols.md §1.6: only the probe's reset is ever sent.
  std::size_t probes = 0;
  for (std::size_t at = session.host_bytes.find('@'); at != std::string::npos;
       at = session.host_bytes.find('@', at + 1)) {
    ++probes;
  }
  EXPECT_EQ(probes, 1u);
  const std::vector<Axes> motion = raw_motion(session);
  ASSERT_GE(motion.size(), 2u);
  EXPECT_EQ(motion[motion.size() - 2], (Axes{500, 0, 0, 0, 0, 0}));
}

}  // namespace
}  // namespace ballmouse::emulator
