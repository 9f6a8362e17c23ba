// The settings record (protocol/bridge_settings.h) through feature report 0x42: defaults, EEPROM
// persistence across a reset, rejection of bad records, the personality switch with its new USB
// identity, and the power-up chord that restores the defaults (docs/bridge.md §6, §9).
#include <gtest/gtest.h>

#include <algorithm>

#include "protocol/hid_descriptor.h"
#include "tests/firmware/bridge_test.h"
#include "tests/firmware/harness/reference_reports.h"
#include "tests/firmware/harness/report_checks.h"

namespace ballmouse::sim {
namespace {

// docs/bridge.md §6: a new record reaches EEPROM within about 70 ms; a new identity attaches
// again after 20 ms plus 250 ms detached.
constexpr Cycles kEepromWritten = milliseconds(200);
constexpr Cycles kReenumeratedWithin = milliseconds(1000);
// docs/bridge.md §6: the record lives at EEPROM address 0.
constexpr std::size_t kRecordAddress = 0;

std::vector<std::uint8_t> record_of(const BridgeSettings& settings) {
  std::vector<std::uint8_t> record(kBridgeSettingsLength);
  EXPECT_EQ(encode_bridge_settings(settings, record.data()), SettingsError::none);
  return record;
}

// Settings that change everything but the USB identity.
BridgeSettings tuned_settings() {
  BridgeSettings settings = default_bridge_settings();
  settings.axis_map.sign[kHidX] = -1;
  settings.axis_map.source[kHidRz] = kHidRy;
  settings.sensitivity = 2 * kSensitivityOne;
  settings.dead_zone = 20;
  settings.dominant_axis = true;
  settings.report_period_ms = 16;
  settings.keep_alive = false;
  return settings;
}

void write_record_to_eeprom(Board& board, const std::vector<std::uint8_t>& record) {
  std::vector<std::uint8_t> eeprom = board.eeprom();
  std::copy(record.begin(), record.end(), eeprom.begin() + kRecordAddress);
  board.set_eeprom(eeprom);
}

using SettingsTest = BridgeTest;

TEST_F(SettingsTest, ABlankEepromMeansTheDefaults) {
  ASSERT_NO_FATAL_FAILURE(enumerate());
  const auto settings = bridge_.read_settings();
  ASSERT_TRUE(settings.has_value());
  EXPECT_EQ(record_of(*settings), record_of(default_bridge_settings()));
}

TEST_F(SettingsTest, AValidRecordInEepromIsUsedFromPowerUp) {
  BridgeSettings stored = tuned_settings();
  stored.personality = Personality::generic;
  write_record_to_eeprom(bridge_.board(), record_of(stored));
  ASSERT_NO_FATAL_FAILURE(enumerate(stored));
  const auto settings = bridge_.read_settings();
  ASSERT_TRUE(settings.has_value());
  EXPECT_EQ(record_of(*settings), record_of(stored));
}

TEST_F(SettingsTest, ACorruptRecordInEepromMeansTheDefaults) {
  BridgeSettings stored = tuned_settings();
  stored.personality = Personality::generic;
  std::vector<std::uint8_t> record = record_of(stored);
  record[12] ^= 0x01;  // the dead zone, now not matching the CRC
  write_record_to_eeprom(bridge_.board(), record);
  ASSERT_NO_FATAL_FAILURE(enumerate());
  const auto settings = bridge_.read_settings();
  ASSERT_TRUE(settings.has_value());
  EXPECT_EQ(record_of(*settings), record_of(default_bridge_settings()));
}

TEST_F(SettingsTest, WrittenSettingsReadBackAndSurviveAReset) {
  ASSERT_NO_FATAL_FAILURE(enumerate());
  const BridgeSettings tuned = tuned_settings();
  const ControlResult written = bridge_.write_settings(tuned);
  ASSERT_TRUE(written.ok()) << outcome_name(written.outcome);
  auto settings = bridge_.read_settings();
  ASSERT_TRUE(settings.has_value());
  EXPECT_EQ(record_of(*settings), record_of(tuned));

  bridge_.run_for(kEepromWritten);
  const std::vector<std::uint8_t> eeprom = bridge_.board().eeprom();
  EXPECT_TRUE(std::equal(eeprom.begin() + kRecordAddress,
                         eeprom.begin() + kRecordAddress + kBridgeSettingsLength,
                         record_of(tuned).begin()))
      << "the record is not at EEPROM address 0";

  bridge_.board().power_cycle();
  ASSERT_NO_FATAL_FAILURE(enumerate(tuned));
  settings = bridge_.read_settings();
  ASSERT_TRUE(settings.has_value());
  EXPECT_EQ(record_of(*settings), record_of(tuned));
}

TEST_F(SettingsTest, ABadRecordStallsAndChangesNothing) {
  ASSERT_NO_FATAL_FAILURE(enumerate());
  std::vector<std::uint8_t> report = {kSettingsReportId};
  const std::vector<std::uint8_t> record = record_of(tuned_settings());
  report.insert(report.end(), record.begin(), record.end());

  std::vector<std::uint8_t> bad_crc = report;
  bad_crc.back() ^= 0xFF;
  EXPECT_EQ(bridge_.set_report(ReportType::feature, bad_crc).outcome, Outcome::stall);
  std::vector<std::uint8_t> short_record(report.begin(), report.end() - 1);
  EXPECT_EQ(bridge_.set_report(ReportType::feature, short_record).outcome, Outcome::stall);
  std::vector<std::uint8_t> bad_version = report;
  bad_version[1] = kBridgeSettingsVersion + 1;
  EXPECT_EQ(bridge_.set_report(ReportType::feature, bad_version).outcome, Outcome::stall);

  const auto settings = bridge_.read_settings();
  ASSERT_TRUE(settings.has_value());
  EXPECT_EQ(record_of(*settings), record_of(default_bridge_settings()));
}

// docs/bridge.md §2: the 3Dconnexion vendor features of spacemouse-pro read as zeros.
TEST_F(SettingsTest, VendorFeatureReportsReadAsZeros) {
  ASSERT_NO_FATAL_FAILURE(enumerate());
  int declared = 0;
  for (int id = 1; id < 0x40; ++id) {
    const auto report_id = static_cast<std::uint8_t>(id);
    const std::size_t length = feature_report_length(Personality::spacemouse_pro, report_id);
    if (length == 0) continue;
    ++declared;
    const ControlResult result = bridge_.get_report(ReportType::feature, report_id, 1 + length);
    ASSERT_TRUE(result.ok()) << "feature " << id << ": " << outcome_name(result.outcome);
    std::vector<std::uint8_t> zeros(1 + length, 0);
    zeros[0] = report_id;
    EXPECT_EQ(result.data, zeros) << "feature " << id;
  }
  EXPECT_GE(declared, 5);
}

// Issue 3: the power-up chord restores the defaults. docs/bridge.md §9: two buttons held
// from power-up until 2 s after the device has reported them.
TEST_F(SettingsTest, TwoButtonsHeldAtPowerUpRestoreTheDefaults) {
  BridgeSettings stored = tuned_settings();
  stored.personality = Personality::generic;
  write_record_to_eeprom(bridge_.board(), record_of(stored));
  bridge_.connect_device("4000flx");
  emulator::PhysicalState chord;
  chord.buttons = 0x0003;
  bridge_.serial().set_state(chord);
  ASSERT_NO_FATAL_FAILURE(enumerate(stored));
  const auto reenumerated =
      bridge_.wait_for_reenumeration(ready_within("4000flx") + milliseconds(3000));
  ASSERT_TRUE(reenumerated.has_value()) << "the defaults (a new identity) never came";
  EXPECT_TRUE(identity_problems(*reenumerated, default_bridge_settings()).empty())
      << testing::PrintToString(identity_problems(*reenumerated, default_bridge_settings()));
  bridge_.run_for(kEepromWritten);
  const std::vector<std::uint8_t> eeprom = bridge_.board().eeprom();
  EXPECT_TRUE(std::equal(eeprom.begin() + kRecordAddress,
                         eeprom.begin() + kRecordAddress + kBridgeSettingsLength,
                         record_of(default_bridge_settings()).begin()));
}

// Issue 3, for every family: the personality switches through the feature report, and the
// bridge comes back with the new VID:PID, strings, report descriptor and button report.
class PersonalityTest : public BridgeWithDeviceTest {
 protected:
  void switch_to(const BridgeSettings& settings) {
    const ControlResult written = bridge_.write_settings(settings);
    ASSERT_TRUE(written.ok()) << outcome_name(written.outcome);
    const auto device = bridge_.wait_for_reenumeration(kReenumeratedWithin);
    ASSERT_TRUE(device.has_value()) << "no detach and attach within 1 s";
    ASSERT_TRUE(device->ok()) << testing::PrintToString(device->problems);
    const auto problems = identity_problems(*device, settings);
    EXPECT_TRUE(problems.empty()) << testing::PrintToString(problems);
  }

  void expect_buttons_reported(const BridgeSettings& settings) {
    const Cycles start = bridge_.board().now();
    bridge_.serial().play(
        button_session(GetParam(), 200 * emulator::kMillisecond, 1200 * emulator::kMillisecond));
    bridge_.run_for(milliseconds(1500));
    const ExpectedReports expected =
        expected_reports(family(), bridge_.serial().device_output(),
                         bridge_.serial().device_output_times(), settings);
    const ReportStreams streams = split_reports(bridge_.take_reports(), settings.personality);
    EXPECT_TRUE(streams.problems.empty()) << testing::PrintToString(streams.problems);
    const auto problems = check_buttons(expected, streams, start, bridge_.board().now());
    EXPECT_TRUE(problems.empty()) << testing::PrintToString(problems);
    EXPECT_GE(streams.buttons.size(), 4u);
  }
};

TEST_P(PersonalityTest, SwitchesThroughTheFeatureReportAndKeepsItAcrossAReset) {
  ASSERT_NO_FATAL_FAILURE(start());
  ASSERT_NO_FATAL_FAILURE(expect_buttons_reported(default_bridge_settings()));

  BridgeSettings generic = default_bridge_settings();
  generic.personality = Personality::generic;
  ASSERT_NO_FATAL_FAILURE(switch_to(generic));
  ASSERT_NO_FATAL_FAILURE(expect_buttons_reported(generic));

  BridgeSettings wired = default_bridge_settings();
  wired.pro_usb_id = ProUsbId::pro_wired_046d_c62b;
  ASSERT_NO_FATAL_FAILURE(switch_to(wired));
  ASSERT_NO_FATAL_FAILURE(expect_buttons_reported(wired));

  bridge_.run_for(kEepromWritten);
  bridge_.board().power_cycle();
  ASSERT_NO_FATAL_FAILURE(enumerate(wired));
}

INSTANTIATE_TEST_SUITE_P(EveryModel, PersonalityTest, testing::ValuesIn(kAllModels),
                         model_test_name);

}  // namespace
}  // namespace ballmouse::sim
