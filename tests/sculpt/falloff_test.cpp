// The decay functions against the definitions and the value table of docs/sculpting.md §3.1 and
// §3.3.
#include "host/sculpt/falloff.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace ballmouse::sculpt {
namespace {

constexpr double kExact = 1e-12;
constexpr double kTable = 5e-7;  // the table is rounded to six places

double f(Falloff falloff, double r) {
  return falloff_weight(falloff, r);
}

TEST(Falloff, EveryFunctionIsOneAtTheApex) {
  for (const Falloff falloff : kFalloffs)
    EXPECT_NEAR(f(falloff, 0.0), 1.0, kExact) << falloff_name(falloff);
}

TEST(Falloff, EveryFunctionStaysWithinZeroAndOne) {
  for (const Falloff falloff : kFalloffs)
    for (int i = 0; i <= 10000; ++i) {
      const double value = f(falloff, i / 10000.0);
      EXPECT_GE(value, 0.0) << falloff_name(falloff) << " at " << i / 10000.0;
      EXPECT_LE(value, 1.0) << falloff_name(falloff) << " at " << i / 10000.0;
    }
}

TEST(Falloff, ZeroAtTheRimExceptBoxAndConstant) {
  for (const Falloff falloff : kFalloffs) {
    const double expected = falloff == Falloff::box || falloff == Falloff::constant ? 1.0 : 0.0;
    EXPECT_NEAR(f(falloff, 1.0), expected, kExact) << falloff_name(falloff);
  }
}

TEST(Falloff, RadiusIsClampedToTheUnitInterval) {
  for (const Falloff falloff : kFalloffs) {
    EXPECT_EQ(f(falloff, -0.5), f(falloff, 0.0)) << falloff_name(falloff);
    EXPECT_EQ(f(falloff, 1.5), f(falloff, 1.0)) << falloff_name(falloff);
  }
}

TEST(Falloff, ExactValuesOfTheTable) {
  const double root2 = std::numbers::sqrt2;
  EXPECT_NEAR(f(Falloff::bell, 0.25), 875.0 / 1024.0, kExact);
  EXPECT_NEAR(f(Falloff::bell, 0.5), 0.5, kExact);
  EXPECT_NEAR(f(Falloff::bell, 0.75), 147.0 / 1024.0, kExact);
  EXPECT_NEAR(f(Falloff::cusp, 0.25), 0.5625, kExact);
  EXPECT_NEAR(f(Falloff::cusp, 0.5), 0.25, kExact);
  EXPECT_NEAR(f(Falloff::cusp, 0.75), 0.0625, kExact);
  EXPECT_NEAR(f(Falloff::single, 0.25), (2.0 + root2) / 4.0, kExact);
  EXPECT_NEAR(f(Falloff::single, 0.5), 0.5, kExact);
  EXPECT_NEAR(f(Falloff::single, 0.75), (2.0 - root2) / 4.0, kExact);
  EXPECT_NEAR(f(Falloff::sine, 0.25), (2.0 - root2) / 4.0, kExact);
  EXPECT_NEAR(f(Falloff::sine, 0.5), 0.5, kExact);
  EXPECT_NEAR(f(Falloff::sine, 0.75), (2.0 + root2) / 4.0, kExact);
  EXPECT_NEAR(f(Falloff::wave, 0.5), 0.25, kExact);
  EXPECT_NEAR(f(Falloff::alps, 0.5), (2.0 - root2) / 4.0, kExact);
  EXPECT_NEAR(f(Falloff::smooth, 0.25), 0.84375, kExact);
  EXPECT_NEAR(f(Falloff::smooth, 0.5), 0.5, kExact);
  EXPECT_NEAR(f(Falloff::smooth, 0.75), 0.15625, kExact);
  EXPECT_NEAR(f(Falloff::sphere, 0.5), std::sqrt(3.0) / 2.0, kExact);
  EXPECT_NEAR(f(Falloff::root, 0.5), root2 / 2.0, kExact);
  EXPECT_NEAR(f(Falloff::root, 0.75), 0.5, kExact);
  EXPECT_NEAR(f(Falloff::inverse_square, 0.25), 0.9375, kExact);
  EXPECT_NEAR(f(Falloff::inverse_square, 0.5), 0.75, kExact);
  EXPECT_NEAR(f(Falloff::inverse_square, 0.75), 0.4375, kExact);
  for (const double r : {0.25, 0.5, 0.75}) {
    EXPECT_NEAR(f(Falloff::sharp, r), f(Falloff::cusp, r), kExact);
    EXPECT_NEAR(f(Falloff::linear, r), 1.0 - r, kExact);
    EXPECT_NEAR(f(Falloff::box, r), 1.0, kExact);
    EXPECT_NEAR(f(Falloff::constant, r), 1.0, kExact);
  }
}

TEST(Falloff, RoundedValuesOfTheTable) {
  EXPECT_NEAR(f(Falloff::wave, 0.25), 0.109835, kTable);
  EXPECT_NEAR(f(Falloff::wave, 0.75), 0.213388, kTable);
  EXPECT_NEAR(f(Falloff::alps, 0.25), 0.057090, kTable);
  EXPECT_NEAR(f(Falloff::alps, 0.75), 0.154329, kTable);
  EXPECT_NEAR(f(Falloff::sphere, 0.25), 0.968246, kTable);
  EXPECT_NEAR(f(Falloff::sphere, 0.75), 0.661438, kTable);
  EXPECT_NEAR(f(Falloff::root, 0.25), 0.866025, kTable);
  EXPECT_NEAR(f(Falloff::single, 0.25), 0.853553, kTable);
  EXPECT_NEAR(f(Falloff::bell, 0.25), 0.854492, kTable);
  EXPECT_NEAR(f(Falloff::bell, 0.75), 0.143555, kTable);
}

TEST(Falloff, ShapesDescribedByTheNotes) {
  // sine: a valley at 1/3 and a full-height ring at 2/3.
  EXPECT_NEAR(f(Falloff::sine, 1.0 / 3.0), 0.0, kExact);
  EXPECT_NEAR(f(Falloff::sine, 2.0 / 3.0), 1.0, kExact);
  // wave: zero at 1/3, a second crest of about 0.363 near r = 0.61.
  EXPECT_NEAR(f(Falloff::wave, 1.0 / 3.0), 0.0, kExact);
  double crest = 0.0;
  double crest_at = 0.0;
  for (int i = 400; i <= 900; ++i)
    if (f(Falloff::wave, i / 1000.0) > crest) {
      crest = f(Falloff::wave, i / 1000.0);
      crest_at = i / 1000.0;
    }
  EXPECT_NEAR(crest, 0.363, 0.001);
  EXPECT_NEAR(crest_at, 0.61, 0.01);
  // alps: peaks 1, 0.6, 0.2 at 0, 0.4, 0.8; zeros at 0.2, 0.6 and 1.
  EXPECT_NEAR(f(Falloff::alps, 0.4), 0.6, kExact);
  EXPECT_NEAR(f(Falloff::alps, 0.8), 0.2, kExact);
  for (const double zero : {0.2, 0.6, 1.0})
    EXPECT_NEAR(f(Falloff::alps, zero), 0.0, kExact);
}

TEST(Falloff, BellIsMonotone) {
  for (int i = 1; i <= 1000; ++i)
    EXPECT_LE(f(Falloff::bell, i / 1000.0), f(Falloff::bell, (i - 1) / 1000.0));
}

TEST(Falloff, SlopesAtApexAndRim) {
  const double h = 1e-6;
  auto slope_at_zero = [&](Falloff falloff) { return (f(falloff, h) - f(falloff, 0.0)) / h; };
  EXPECT_NEAR(slope_at_zero(Falloff::cusp), -2.0, 1e-4);
  EXPECT_NEAR(slope_at_zero(Falloff::wave), -1.0, 1e-4);
  EXPECT_NEAR(slope_at_zero(Falloff::alps), -1.0 - 5.0 * std::numbers::pi / 2.0, 1e-4);
  // No crease at the rim for the paper's non-constant functions.
  for (const Falloff falloff :
       {Falloff::bell, Falloff::cusp, Falloff::single, Falloff::sine, Falloff::wave, Falloff::alps})
    EXPECT_NEAR((f(falloff, 1.0) - f(falloff, 1.0 - h)) / h, 0.0, 1e-4) << falloff_name(falloff);
  // Blender's linear does leave one.
  EXPECT_NEAR((f(Falloff::linear, 1.0) - f(Falloff::linear, 1.0 - h)) / h, -1.0, 1e-6);
}

TEST(Falloff, NamesRoundTrip) {
  for (const Falloff falloff : kFalloffs)
    EXPECT_EQ(falloff_from_name(falloff_name(falloff)), falloff);
  EXPECT_EQ(falloff_name(Falloff::inverse_square), "inverse-square");
  EXPECT_EQ(falloff_from_name("inverse_square"), std::nullopt);
  EXPECT_EQ(falloff_from_name("Bell"), std::nullopt);
}

}  // namespace
}  // namespace ballmouse::sculpt
