// The main of every firmware-in-the-loop program: gtest's, plus the one-line tally the
// firmware-in-the-loop suite promises ("N passed, N failed"), printed last.
#include <gtest/gtest.h>

#include <cstdio>

namespace {

class Tally : public testing::EmptyTestEventListener {
  void OnTestProgramEnd(const testing::UnitTest& unit) override {
    std::printf("firmware-in-the-loop: %d passed, %d failed\n", unit.successful_test_count(),
                unit.failed_test_count());
    std::fflush(stdout);
  }
};

}  // namespace

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  testing::UnitTest::GetInstance()->listeners().Append(new Tally);
  return RUN_ALL_TESTS();
}
