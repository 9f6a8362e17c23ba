#include "host/emulator/script.h"

#include <gtest/gtest.h>

#include <sstream>

namespace ballmouse::emulator {
namespace {

std::vector<ScriptStep> parse(const std::string& text, Family family = Family::spaceball) {
  std::istringstream input(text);
  return parse_script(input, family);
}

std::string error_of(const std::string& text) {
  try {
    parse(text);
  } catch (const ScriptError& error) {
    return error.what();
  }
  return "";
}

TEST(Script, ReadsRawButtonsAndEventsSortedByTime) {
  const auto steps = parse(
      "{\"t\":2.5,\"buttons\":3}\n"
      "\n"
      "{\"t\":1.25,\"raw\":[1,-2,3,-4,5,-6]}\n"
      "{\"t\":3,\"event\":\"self-reset\"}\n");
  ASSERT_EQ(steps.size(), 3u);
  EXPECT_EQ(steps[0].at, 1250 * kMillisecond);
  EXPECT_EQ(*steps[0].raw, (std::array<std::int16_t, 6>{1, -2, 3, -4, 5, -6}));
  EXPECT_FALSE(steps[0].buttons);
  EXPECT_EQ(steps[1].at, 2500 * kMillisecond);
  EXPECT_EQ(*steps[1].buttons, 3);
  EXPECT_FALSE(steps[1].raw);
  EXPECT_EQ(steps[2].action, ScriptAction::self_reset);
}

TEST(Script, CanonicalAxesBecomeWireOrderOfTheFamily) {
  // docs/protocols.md §5: Magellan canonical = [X, Y, -Z, A, B, -C].
  const auto magellan = parse("{\"t\":0,\"axes\":[1,2,3,4,5,6]}", Family::magellan);
  EXPECT_EQ(*magellan[0].raw, (std::array<std::int16_t, 6>{1, 2, -3, 4, 5, -6}));
  const auto spaceball = parse("{\"t\":0,\"axes\":[1,2,3,4,5,6]}", Family::spaceball);
  EXPECT_EQ(*spaceball[0].raw, (std::array<std::int16_t, 6>{1, 2, 3, 4, 5, 6}));
}

TEST(Script, ErrorsNameTheLineAndTheProblem) {
  EXPECT_EQ(error_of("{\"t\":0,\"buttons\":1}\nnot json\n")
                .rfind("2:2: syntax error while parsing value", 0),
            0u);
  EXPECT_NE(error_of("{\"buttons\":1}").find("\"t\""), std::string::npos);
  EXPECT_NE(error_of("{\"t\":1,\"raw\":[1,2,3]}").find("6 integers"), std::string::npos);
  EXPECT_NE(error_of("{\"t\":1,\"raw\":[1,2,3,4,5,40000]}").find("-32768..32767"),
            std::string::npos);
  EXPECT_NE(error_of("{\"t\":1,\"event\":\"explode\"}").find("explode"), std::string::npos);
  EXPECT_NE(error_of("{\"t\":1}").find("sets nothing"), std::string::npos);
  EXPECT_NE(error_of("{\"t\":-1,\"buttons\":0}").find("not negative"), std::string::npos);
}

// Found writing fuzz_emulator_script, whose per-line check traps on both: 2^64 - 1 read as a
// long was -1, and a time past what Micros holds came out negative.
TEST(Script, RefusesIntegersPastSixtyFourBitsAndTimesPastMicros) {
  EXPECT_NE(error_of("{\"t\":1,\"raw\":[18446744073709551615,0,0,0,0,0]}").find("-32768..32767"),
            std::string::npos);
  EXPECT_NE(error_of("{\"t\":1,\"axes\":[0,0,0,0,0,9223372036854775808]}").find("-32768..32767"),
            std::string::npos);
  EXPECT_NE(error_of("{\"t\":1,\"buttons\":18446744073709551615}").find("0..65535"),
            std::string::npos);
  EXPECT_NE(error_of("{\"t\":1e300,\"buttons\":0}").find("at most 1e12"), std::string::npos);
  EXPECT_EQ(parse("{\"t\":1e12,\"buttons\":0}")[0].at, 1000000000000 * kSecond);
}

// Found by fuzz_emulator_script: a number too large for a double escaped as nlohmann's
// out_of_range and ended the program.
TEST(Script, ANumberTooLargeNamesItsLine) {
  EXPECT_EQ(error_of("{\"t\":0,\"buttons\":1}\n{\"t\":2.5e32768,\"buttons\":0}\n"),
            "2:14: number overflow parsing '2.5e32768'");
}

TEST(Generator, TourMovesEveryAxisBothWaysAndRestsAtZero) {
  std::array<bool, 6> positive{}, negative{};
  bool buttons_pressed = false;
  bool rest_seen = false;
  for (Micros t = 0; t < 16 * kSecond; t += 10 * kMillisecond) {
    const PhysicalState state = generated_state(Family::spaceball, t);
    bool all_zero = true;
    for (int axis = 0; axis < 6; ++axis) {
      positive[axis] = positive[axis] || state.raw[axis] > 0;
      negative[axis] = negative[axis] || state.raw[axis] < 0;
      all_zero = all_zero && state.raw[axis] == 0;
    }
    rest_seen = rest_seen || all_zero;
    buttons_pressed = buttons_pressed || state.buttons != 0;
  }
  for (int axis = 0; axis < 6; ++axis) {
    EXPECT_TRUE(positive[axis]) << "axis " << axis;
    EXPECT_TRUE(negative[axis]) << "axis " << axis;
  }
  EXPECT_TRUE(rest_seen);
  EXPECT_TRUE(buttons_pressed);
  EXPECT_EQ(generated_state(Family::spaceball, 3 * kSecond),
            generated_state(Family::spaceball, 19 * kSecond));
}

}  // namespace
}  // namespace ballmouse::emulator
