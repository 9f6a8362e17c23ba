// Which vertex ranges a partial upload sends.
#include "host/app/render/upload_ranges.h"

#include <gtest/gtest.h>

namespace ballmouse::app {
namespace {

TEST(MergeRuns, JoinsRunsSeparatedByAtMostTheGap) {
  const std::vector<sculpt::Deformation::Run> runs = {{0, 2}, {5, 1}, {6, 3}, {20, 4}, {60, 1}};
  EXPECT_EQ(merge_runs(runs, 3), (std::vector<VertexRange>{{0, 9}, {20, 4}, {60, 1}}));
  EXPECT_EQ(merge_runs(runs, 0), (std::vector<VertexRange>{{0, 2}, {5, 4}, {20, 4}, {60, 1}}));
  EXPECT_EQ(merge_runs(runs, 100), (std::vector<VertexRange>{{0, 61}}));
  EXPECT_TRUE(merge_runs({}, 3).empty());
}

}  // namespace
}  // namespace ballmouse::app
