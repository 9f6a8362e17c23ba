// `ballmouse hid-decode` end to end (docs/hid-devices.md §6.5): descriptor and reports written to
// files, the built tool run on them, JSON lines on stdout, the layout on stderr, and the exit
// status.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <sstream>
#include <string>
#include <vector>

#include "input/hid_test_descriptors.h"

namespace ballmouse::input {
namespace {

using test::Bytes;

struct ToolRun {
  int status = -1;
  std::vector<std::string> out;  // stdout lines
  std::string err;
};

class HidDecodeCli : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = std::filesystem::temp_directory_path() /
           ("ballmouse-hid-decode-" + std::to_string(::getpid()) + "-" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    std::filesystem::create_directories(dir_);
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }

  std::string write(const std::string& name, const std::string& content) {
    const std::filesystem::path path = dir_ / name;
    std::ofstream(path, std::ios::binary) << content;
    return path.string();
  }
  std::string write(const std::string& name, const Bytes& bytes) {
    return write(name, std::string(bytes.begin(), bytes.end()));
  }

  // Runs `ballmouse hid-decode ARGS`, standard input from `stdin_file` when given.
  ToolRun run_tool(const std::string& arguments, const std::string& stdin_file = "/dev/null") {
    const std::string out = (dir_ / "stdout").string();
    const std::string err = (dir_ / "stderr").string();
    const std::string command = std::string(BALLMOUSE_TOOL_PATH) + " hid-decode " + arguments +
                                " <" + stdin_file + " >" + out + " 2>" + err;
    ToolRun result;
    const int status = std::system(command.c_str());
    result.status = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    std::ifstream out_file(out);
    for (std::string line; std::getline(out_file, line);)
      result.out.push_back(line);
    std::ifstream err_file(err);
    result.err.assign(std::istreambuf_iterator<char>(err_file), std::istreambuf_iterator<char>());
    return result;
  }

  std::filesystem::path dir_;
};

TEST_F(HidDecodeCli, SplitReportsGiveMotionOnceBothHalvesAreKnown) {
  const std::string descriptor = write("navigator.bin", test::space_navigator_descriptor());
  // X=100 Y=200 Z=300, Rx=10 Ry=20 Rz=30, then the first zero round, then button 1.
  const std::string reports = write("reports.txt",
                                    "01 64 00 c8 00 2c 01\n"
                                    "02 0a 00 14 00 1e 00\n"
                                    "\n"
                                    "01 00 00 00 00 00 00\n"
                                    "02 00 00 00 00 00 00\n"
                                    "03 01 00\n");
  const ToolRun result =
      run_tool("--descriptor " + descriptor + " --vid 0x046d --pid 0xc626 " + reports);
  EXPECT_EQ(result.status, 0) << result.err;
  EXPECT_EQ(result.out, (std::vector<std::string>{
                            R"({"type":"motion","axes":[100,-300,-200,10,-30,-20]})",
                            R"({"type":"motion","axes":[0,0,0,10,-30,-20]})",
                            R"({"type":"motion","axes":[0,0,0,0,0,0]})",
                            R"({"type":"buttons","mask":1})",
                        }));
  EXPECT_NE(result.err.find("split layout, axes in reports 1 and 2, from the descriptor"),
            std::string::npos)
      << result.err;
  EXPECT_NE(result.err.find("3Dconnexion USB frame"), std::string::npos) << result.err;
}

TEST_F(HidDecodeCli, HexDescriptorAndNoVendorMeansValuesPassThrough) {
  const std::string descriptor =
      write("wireless.hex", test::to_hex(test::space_mouse_wireless_descriptor()) + "\n");
  const std::string reports = write("reports.txt",
                                    "01 01 00 02 00 03 00 04 00 05 00 06 00\n"
                                    "17 64 01\n"
                                    "01010002000300040005000600\n");
  const ToolRun result = run_tool("--descriptor " + descriptor + " " + reports);
  EXPECT_EQ(result.status, 0) << result.err;
  EXPECT_EQ(result.out, (std::vector<std::string>{
                            R"({"type":"motion","axes":[1,2,3,4,5,6]})",
                            R"({"type":"motion","axes":[1,2,3,4,5,6]})",
                        }));
  EXPECT_NE(result.err.find("passed through"), std::string::npos) << result.err;
}

TEST_F(HidDecodeCli, ReportsFromStandardInputWithDecimalIds) {
  const std::string descriptor = write("wireless.bin", test::space_mouse_wireless_descriptor());
  const std::string input = write("stdin.txt", "01 01 00 02 00 03 00 04 00 05 00 06 00\n");
  const ToolRun result = run_tool("--descriptor " + descriptor + " --vid 9583 --pid 50734", input);
  EXPECT_EQ(result.status, 0) << result.err;
  EXPECT_EQ(result.out,
            (std::vector<std::string>{R"({"type":"motion","axes":[1,-3,-2,4,-6,-5]})"}));
}

TEST_F(HidDecodeCli, EnterpriseKeyNumbersMakeAWideMask) {
  const std::string descriptor = write("enterprise.bin", test::space_mouse_enterprise_descriptor());
  const std::string reports = write("reports.txt",
                                    "03 01 00 00 00\n"
                                    "1c 24 00 00 00 00 00 00 00 00 00 00 00\n"
                                    "1d 25 00 00 00 00 00 00 00 00 00 00 00\n"
                                    "1c 00 00 00 00 00 00 00 00 00 00 00 00\n");
  const ToolRun result = run_tool("--descriptor " + descriptor + " " + reports);
  EXPECT_EQ(result.status, 0) << result.err;
  EXPECT_EQ(result.out, (std::vector<std::string>{
                            R"({"type":"buttons","mask":1})",
                            R"({"type":"buttons","mask":34359738369})",  // 1 + 2^35
                            R"({"type":"buttons","mask":1})",
                        }));
}

TEST_F(HidDecodeCli, TheBridgeDescriptorDecodesItsOwnReports) {
  const std::string descriptor =
      write("bridge.bin", test::bridge_descriptor(Personality::spacemouse_pro));
  const std::string reports = write("reports.txt",
                                    "01 5e 01 a2 fe 00 00\n"
                                    "02 00 00 00 00 01 00\n"
                                    "03 37 f1 c0 07 00 00\n");
  const ToolRun result =
      run_tool("--descriptor " + descriptor + " --vid 0x256f --pid 0xc631 " + reports);
  EXPECT_EQ(result.status, 0) << result.err;
  EXPECT_EQ(result.out, (std::vector<std::string>{
                            R"({"type":"motion","axes":[350,0,350,0,-1,0]})",
                            R"({"type":"buttons","mask":130085175})",  // 0x07C0F137
                        }));
}

TEST_F(HidDecodeCli, AMalformedDescriptorIsOneLineAndAFailure) {
  const std::string descriptor = write("bad.bin", Bytes{0x05, 0x01, 0x09, 0x08, 0xA1, 0x01});
  const std::string reports = write("reports.txt", "01 00 00 00 00 00 00\n");
  const ToolRun result = run_tool("--descriptor " + descriptor + " " + reports);
  EXPECT_EQ(result.status, 1);
  EXPECT_TRUE(result.out.empty());
  EXPECT_EQ(result.err,
            "ballmouse hid-decode: malformed report descriptor: 1 collection(s) left open at the "
            "end at byte 6\n");
}

TEST_F(HidDecodeCli, OddHexDescriptorAndBadOptionsFail) {
  const std::string odd = write("odd.hex", "05 01 0");
  EXPECT_EQ(run_tool("--descriptor " + odd).status, 1);
  const std::string descriptor = write("navigator.bin", test::space_navigator_descriptor());
  EXPECT_EQ(run_tool("--descriptor " + descriptor + " --vid 0x046d").status, 1);
  EXPECT_EQ(run_tool("--descriptor " + descriptor + " --vid 0x1046d --pid 1").status, 1);
  EXPECT_NE(run_tool("--descriptor " + (dir_ / "missing").string()).status, 0);
  EXPECT_NE(run_tool("").status, 0);  // --descriptor is required
}

TEST_F(HidDecodeCli, ALineThatIsNotHexIsReportedAndTheRestDecoded) {
  const std::string descriptor = write("wireless.bin", test::space_mouse_wireless_descriptor());
  const std::string reports = write("reports.txt",
                                    "01 zz\n"
                                    "01 01 00 02 00 03 00 04 00 05 00 06 00\n");
  const ToolRun result = run_tool("--descriptor " + descriptor + " " + reports);
  EXPECT_EQ(result.status, 1);
  EXPECT_NE(result.err.find("line 1 is not a report in hex"), std::string::npos) << result.err;
  EXPECT_EQ(result.out.size(), 1u);
}

}  // namespace
}  // namespace ballmouse::input
