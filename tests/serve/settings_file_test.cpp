// The settings file of `ballmouse serve`: defaults while there is none, what `bridge get` prints
// read back as the same settings, errors that name the file and line and leave it untouched.
#include "host/serve/settings_file.h"

#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>

namespace ballmouse::serve {
namespace {

class SettingsFileTest : public ::testing::Test {
 protected:
  void SetUp() override {
    directory_ = std::filesystem::temp_directory_path() /
                 ("ballmouse-serve-settings-" + std::to_string(::getpid()));
    std::filesystem::remove_all(directory_);
  }
  void TearDown() override { std::filesystem::remove_all(directory_); }

  std::filesystem::path directory_;
};

std::string read_all(const std::filesystem::path& path) {
  std::ifstream file(path);
  return {std::istreambuf_iterator<char>(file), {}};
}

TEST_F(SettingsFileTest, NoFileHoldsTheDefaults) {
  std::string error;
  const std::optional<BridgeSettings> settings = load_settings(directory_ / "none.conf", error);
  ASSERT_TRUE(settings) << error;
  EXPECT_EQ(settings->dead_zone, default_bridge_settings().dead_zone);
}

TEST_F(SettingsFileTest, SavedSettingsReadBack) {
  BridgeSettings settings = default_bridge_settings();
  settings.personality = Personality::generic;
  settings.sensitivity = 0x0080;
  settings.axis_map.sign[2] = -1;
  const std::filesystem::path path = directory_ / "deep" / "serve-ttyS0.conf";
  ASSERT_EQ(save_settings(path, settings), "");
  EXPECT_NE(read_all(path).find("personality generic\n"), std::string::npos) << read_all(path);
  std::string error;
  const std::optional<BridgeSettings> back = load_settings(path, error);
  ASSERT_TRUE(back) << error;
  EXPECT_EQ(back->personality, Personality::generic);
  EXPECT_EQ(back->sensitivity, 0x0080);
  EXPECT_EQ(back->axis_map.sign[2], -1);
}

TEST_F(SettingsFileTest, ABadLineNamesFileAndLine) {
  std::filesystem::create_directories(directory_);
  const std::filesystem::path path = directory_ / "bad.conf";
  const std::string text = "# comment\n\ndead-zone 7\nsensitivity lots\n";
  std::ofstream(path) << text;
  std::string error;
  EXPECT_FALSE(load_settings(path, error));
  EXPECT_NE(error.find(path.string() + ":4: "), std::string::npos) << error;
  EXPECT_EQ(read_all(path), text);

  std::ofstream(path) << "dead-zone\n";
  EXPECT_FALSE(load_settings(path, error));
  EXPECT_NE(error.find(":1: expected KEY VALUE"), std::string::npos) << error;
}

TEST_F(SettingsFileTest, TheDefaultPathIsPerPortUnderXdgConfigHome) {
  ::setenv("XDG_CONFIG_HOME", "/config", 1);
  EXPECT_EQ(default_settings_path("/dev/ttyUSB0"), "/config/ballmouse/serve-ttyUSB0.conf");
  ::unsetenv("XDG_CONFIG_HOME");
  ::setenv("HOME", "/home/me", 1);
  EXPECT_EQ(default_settings_path("/dev/ttyS1"), "/home/me/.config/ballmouse/serve-ttyS1.conf");
}

}  // namespace
}  // namespace ballmouse::serve
