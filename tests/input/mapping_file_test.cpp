// The user's mapping file: where it lives, what it may say, the errors that name the key, and
// that reading it never writes it.
#include "host/input/mapping_file.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <optional>
#include <sstream>

namespace ballmouse::input {
namespace {

namespace fs = std::filesystem;

// Sets (or unsets) an environment variable for one test and puts it back afterwards.
class ScopedEnvironment {
 public:
  ScopedEnvironment(const char* name, const char* value) : name_(name) {
    if (const char* old = std::getenv(name)) old_ = old;
    if (value) {
      setenv(name, value, 1);
    } else {
      unsetenv(name);
    }
  }
  ~ScopedEnvironment() {
    if (old_) {
      setenv(name_, old_->c_str(), 1);
    } else {
      unsetenv(name_);
    }
  }

 private:
  const char* name_;
  std::optional<std::string> old_;
};

fs::path scratch_folder() {
  return fs::temp_directory_path() / ("ballmouse-mapping-" + std::to_string(getpid()));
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

std::string error_for(const std::string& text) {
  try {
    mapping_from_json(nlohmann::json::parse(text));
  } catch (const MappingError& error) {
    return error.what();
  }
  return "no error";
}

TEST(MappingFile, EveryKeyIsReadAndTheRestKeepsItsDefault) {
  const InputMapping mapping = mapping_from_json(nlohmann::json::parse(R"({
    "axes": {"ty": {"source": "tz", "invert": true}, "rz": {"sensitivity": 0.5}},
    "sensitivity": 2.5, "dead_zone": 12, "lock": "rotation", "dominant_axis": true,
    "smoothing": 0.25})"));
  InputMapping expected;
  expected.axes[1].source = 2;
  expected.axes[1].invert = true;
  expected.axes[5].sensitivity = 0.5;
  expected.sensitivity = 2.5;
  expected.dead_zone = 12;
  expected.lock = MotionLock::rotation;
  expected.dominant_axis = true;
  expected.smoothing = 0.25;
  EXPECT_EQ(mapping, expected);
  EXPECT_EQ(mapping_from_json(nlohmann::json::object()), InputMapping{}) << "{} is the defaults";
}

TEST(MappingFile, TheDefaultsAsWritten) {
  EXPECT_EQ(mapping_to_json(InputMapping{}).dump(),
            R"({"axes":{"tx":{"source":"tx","invert":false,"sensitivity":1.0},)"
            R"("ty":{"source":"ty","invert":false,"sensitivity":1.0},)"
            R"("tz":{"source":"tz","invert":false,"sensitivity":1.0},)"
            R"("rx":{"source":"rx","invert":false,"sensitivity":1.0},)"
            R"("ry":{"source":"ry","invert":false,"sensitivity":1.0},)"
            R"("rz":{"source":"rz","invert":false,"sensitivity":1.0}},)"
            R"("sensitivity":1.0,"dead_zone":0,"lock":"none","dominant_axis":false,)"
            R"("smoothing":0.0})");
}

TEST(MappingFile, ErrorsNameTheKey) {
  EXPECT_EQ(error_for(R"({"sensitivty": 2})"),
            "sensitivty: unknown key (known keys: axes, sensitivity, dead_zone, lock, "
            "dominant_axis, smoothing)");
  EXPECT_EQ(error_for(R"({"axes": {"ty": {"sensitivity": "fast"}}})"),
            "axes.ty.sensitivity: expected a number from 0 to 100, got \"fast\"");
  EXPECT_EQ(error_for(R"({"axes": {"ty": {"sensitivity": 101}}})"),
            "axes.ty.sensitivity: expected a number from 0 to 100, got 101");
  EXPECT_EQ(error_for(R"({"axes": {"tw": {}}})"),
            "axes.tw: unknown key (known keys: tx, ty, tz, rx, ry, rz)");
  EXPECT_EQ(error_for(R"({"axes": {"tx": {"flip": true}}})"),
            "axes.tx.flip: unknown key (known keys: source, invert, sensitivity)");
  EXPECT_EQ(error_for(R"({"axes": {"tx": {"source": "z"}}})"),
            "axes.tx.source: expected one of \"tx\", \"ty\", \"tz\", \"rx\", \"ry\", \"rz\", got "
            "\"z\"");
  EXPECT_EQ(error_for(R"({"axes": {"rx": {"invert": 1}}})"),
            "axes.rx.invert: expected true or false, got 1");
  EXPECT_EQ(error_for(R"({"axes": []})"), "axes: expected an object, got []");
  EXPECT_EQ(error_for(R"({"dead_zone": 2.5})"),
            "dead_zone: expected an integer from 0 to 32767, got 2.5");
  EXPECT_EQ(error_for(R"({"dead_zone": -1})"),
            "dead_zone: expected an integer from 0 to 32767, got -1");
  EXPECT_EQ(error_for(R"({"lock": "both"})"),
            "lock: expected \"none\", \"translation\" or \"rotation\", got \"both\"");
  EXPECT_EQ(error_for(R"({"smoothing": 1})"),
            "smoothing: expected a number from 0 to below 1, got 1");
  EXPECT_EQ(error_for(R"({"dominant_axis": "yes"})"),
            "dominant_axis: expected true or false, got \"yes\"");
  EXPECT_EQ(error_for("[]"), "expected a JSON object, got []");
}

TEST(MappingFile, LivesUnderXdgConfigHomeElseUnderHome) {
  {
    ScopedEnvironment config("XDG_CONFIG_HOME", "/home/ada/.cfg");
    ScopedEnvironment home("HOME", "/home/ada");
    EXPECT_EQ(default_mapping_path(), fs::path("/home/ada/.cfg/ballmouse/input.json"));
  }
  {
    ScopedEnvironment config("XDG_CONFIG_HOME", nullptr);
    ScopedEnvironment home("HOME", "/home/ada");
    EXPECT_EQ(default_mapping_path(), fs::path("/home/ada/.config/ballmouse/input.json"));
  }
  {
    // The XDG Base Directory rules ignore a relative path.
    ScopedEnvironment config("XDG_CONFIG_HOME", "relative/cfg");
    ScopedEnvironment home("HOME", "/home/ada");
    EXPECT_EQ(default_mapping_path(), fs::path("/home/ada/.config/ballmouse/input.json"));
  }
  {
    ScopedEnvironment config("XDG_CONFIG_HOME", nullptr);
    ScopedEnvironment home("HOME", nullptr);
    EXPECT_TRUE(default_mapping_path().empty());
  }
}

TEST(MappingFile, NoFileMeansTheDefaults) {
  const fs::path folder = scratch("empty-config");
  fs::create_directories(folder);
  ScopedEnvironment config("XDG_CONFIG_HOME", folder.c_str());
  EXPECT_EQ(load_user_mapping(), InputMapping{});
  EXPECT_FALSE(fs::exists(folder / "ballmouse")) << "reading creates nothing";
}

TEST(MappingFile, UserFileIsReadWithCommentsAndNeverRewritten) {
  const fs::path folder = scratch("config");
  fs::create_directories(folder / "ballmouse");
  const fs::path path = folder / "ballmouse" / "input.json";
  const std::string text =
      "// mine\n{\n  \"dead_zone\": 40, /* a worn ball */ \"lock\": \"translation\"\n}\n";
  std::ofstream(path) << text;
  const auto written_at = fs::last_write_time(path);

  ScopedEnvironment config("XDG_CONFIG_HOME", folder.c_str());
  const InputMapping mapping = load_user_mapping();
  EXPECT_EQ(mapping.dead_zone, 40);
  EXPECT_EQ(mapping.lock, MotionLock::translation);

  std::ifstream file(path);
  std::stringstream again;
  again << file.rdbuf();
  EXPECT_EQ(again.str(), text);
  EXPECT_EQ(fs::last_write_time(path), written_at);
}

TEST(MappingFile, BadFileErrorsNameThePathAndTheKey) {
  const fs::path path = scratch("bad.json");
  std::ofstream(path) << R"({"axes": {"rz": {"invert": "no"}}})";
  try {
    load_mapping(path);
    ADD_FAILURE() << "accepted";
  } catch (const MappingError& error) {
    EXPECT_EQ(std::string(error.what()),
              path.string() + ": axes.rz.invert: expected true or false, got \"no\"");
  }

  std::ofstream(path) << R"({"dead_zone": 4,})";
  try {
    load_mapping(path);
    ADD_FAILURE() << "accepted";
  } catch (const MappingError& error) {
    EXPECT_EQ(std::string(error.what()).rfind(path.string() + ":1:17: syntax error", 0), 0u)
        << error.what();
  }

  EXPECT_THROW(load_mapping(scratch("absent.json")), MappingError);
}

// A number too large for a double was nlohmann's out_of_range, which nobody caught: the program
// ended on std::terminate (found by fuzz_emulator_script in the same parsing code).
TEST(MappingFile, ANumberTooLargeIsASyntaxErrorWithItsPlace) {
  const fs::path path = scratch("huge.json");
  std::ofstream(path) << "{\n  \"smoothing\": 1e999\n}\n";
  try {
    load_mapping(path);
    ADD_FAILURE() << "accepted";
  } catch (const MappingError& error) {
    EXPECT_EQ(std::string(error.what()), path.string() + ":2:20: number overflow parsing '1e999'");
  }
}

TEST(MappingFile, SavedWhenAskedAndReadBackTheSame) {
  const fs::path path = scratch("saved") / "nested" / "input.json";
  InputMapping mapping;
  mapping.axes[2].source = 4;
  mapping.axes[2].sensitivity = 0.75;
  mapping.smoothing = 0.5;
  save_mapping(mapping, path);
  EXPECT_EQ(load_mapping(path), mapping);
  EXPECT_FALSE(fs::exists(path.string() + ".partial"));
}

}  // namespace
}  // namespace ballmouse::input
