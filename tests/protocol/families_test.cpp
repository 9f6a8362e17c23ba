#include "protocol/families.h"

#include <gtest/gtest.h>

#include <set>
#include <string>

#include "protocol/names.h"

namespace ballmouse {
namespace {

constexpr Family kEveryFamily[] = {Family::spaceball, Family::magellan, Family::spaceorb};

TEST(Families, EveryFamilyHasOneRowAndUnknownNone) {
  EXPECT_EQ(family_row(Family::unknown), nullptr);
  std::set<Family> seen;
  for (const FamilyRow& row : kFamilies)
    EXPECT_TRUE(seen.insert(row.family).second);
  for (const Family family : kEveryFamily) {
    ASSERT_NE(family_row(family), nullptr);
    EXPECT_EQ(family_row(family)->family, family);
  }
  EXPECT_EQ(seen.size(), std::size(kEveryFamily));
}

// 8.3 and 8.4: the order of detection and of the probe phases is the table's.
TEST(Families, TheTableIsInDetectionOrder) {
  ASSERT_EQ(kFamilyCount, 3u);
  EXPECT_EQ(kFamilies[0].family, Family::spaceball);
  EXPECT_EQ(kFamilies[1].family, Family::magellan);
  EXPECT_EQ(kFamilies[2].family, Family::spaceorb);
}

TEST(Families, NamesAndLabelsComeFromTheRows) {
  EXPECT_STREQ(family_name(Family::spaceball), "spaceball");
  EXPECT_STREQ(family_name(Family::magellan), "magellan");
  EXPECT_STREQ(family_name(Family::spaceorb), "spaceorb");
  EXPECT_STREQ(family_name(Family::unknown), "unknown");
  EXPECT_STREQ(family_row(Family::magellan)->label, "Magellan-protocol device");
  EXPECT_STREQ(model_name(Model::sb4000flx), "4000FLX");
  EXPECT_STREQ(model_name(Model::unknown), "unknown");
  EXPECT_STREQ(model_row(Model::cadman)->label, "CadMan");
  EXPECT_EQ(model_row(Model::unknown), nullptr);
}

TEST(Families, EveryModelHasOneRowOfAKnownFamily) {
  std::set<Model> seen;
  std::set<std::string> names;
  for (const ModelRow& row : kModels) {
    EXPECT_TRUE(seen.insert(row.model).second) << row.name;
    EXPECT_TRUE(names.insert(row.name).second) << row.name;
    EXPECT_NE(row.model, Model::unknown);
    EXPECT_NE(family_row(row.family), nullptr) << row.name;
    EXPECT_EQ(model_family(row.model), row.family);
  }
  EXPECT_EQ(seen.size(), static_cast<size_t>(Model::avenger));
  EXPECT_EQ(model_family(Model::unknown), Family::unknown);
}

}  // namespace
}  // namespace ballmouse
