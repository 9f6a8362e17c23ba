// The panels, driven with the mouse: what each shows of the session and the device, and the
// command each click sends, applied to the session to check its effect.
#include <gtest/gtest.h>

#include <unistd.h>
#include <filesystem>
#include <fstream>

#include "host/sculpt/falloff.h"
#include "tests/ui/ui_harness.h"

namespace ballmouse::app::testing {
namespace {

using sculpt::Tool;

TEST(ToolPalette, ClickingAToolSendsTheToolCommand) {
  UiHarness ui;
  const UiRequests requests = ui.click("Tools", "Deform (D)");
  const std::vector<sculpt::CommandEvent> sent = commands(requests);
  ASSERT_EQ(sent.size(), 1u);
  EXPECT_EQ(sent[0].name, "tool");
  EXPECT_EQ(sent[0].arguments, nlohmann::json({{"tool", "deform"}}));
  ui.apply(requests);
  EXPECT_EQ(ui.session.tool(), Tool::deform);
}

TEST(ToolPalette, TheMouseOverAPanelBelongsToTheInterfaceAndElsewhereToTheView) {
  UiHarness ui;
  const std::optional<ImVec2> button = ui.locate("Tools", "Select (S)");
  ASSERT_TRUE(button);
  ImGui::GetIO().MousePos = ImVec2(640.0f, 300.0f);
  ui.frame();
  // Decided by the position asked about, not by where ImGui last saw the pointer.
  EXPECT_TRUE(ui_takes_mouse_at({button->x, button->y}));
  EXPECT_FALSE(ui_takes_mouse_at({640.0, 300.0}));
  ImGui::GetIO().MousePos = *button;
  ui.frame();
  EXPECT_TRUE(ui_takes_mouse_at({button->x, button->y}));
  EXPECT_FALSE(ui_takes_mouse_at({640.0, 300.0}));
}

TEST(ToolPalette, ElementAndSweepSettingsGoToTheSession) {
  UiHarness ui;
  ui.apply(ui.click("Tools", "edge"));
  EXPECT_EQ(ui.session.element(), sculpt::Element::edge);
  ui.apply(ui.click("Tools", "toggle"));
  EXPECT_EQ(ui.session.sweep_settings().mode, sculpt::SweepMode::toggle);
  ui.apply(ui.click("Tools", "See-through (back faces too)"));
  EXPECT_FALSE(ui.session.sweep_settings().visible_only);
  ui.apply(ui.click("Tools", "y"));
  ASSERT_TRUE(ui.session.mirror());
  EXPECT_EQ(ui.session.mirror()->normal, glm::dvec3(0.0, 1.0, 0.0));
}

TEST(ToolPalette, ChangingTheMirrorAxisKeepsThePlanesOffset) {
  UiHarness ui;
  ui.apply(command("mirror", {{"axis", "x"}, {"offset", 0.25}}));
  ui.apply(ui.click("Tools", "z"));
  ASSERT_TRUE(ui.session.mirror());
  EXPECT_EQ(ui.session.mirror()->normal, glm::dvec3(0.0, 0.0, 1.0));
  EXPECT_EQ(ui.session.mirror()->offset, 0.25);
  ui.apply(ui.click("Tools", "none"));
  EXPECT_FALSE(ui.session.mirror());
}

TEST(ToolPalette, PolygonizeUsesTheVerticesInTheOrderTheyWereSelected) {
  UiHarness ui;
  ui.apply(command("primitive", {{"shape", "grid"}, {"segments", 2}}));
  for (const int v : {4, 0, 1}) {
    ui.apply(command("select", {{"mode", "add"}, {"vertices", {v}}}));
    ui.frame();
  }
  const std::vector<sculpt::CommandEvent> sent = commands(ui.click("Tools", "Polygonize"));
  ASSERT_EQ(sent.size(), 1u);
  EXPECT_EQ(sent[0].name, "polygonize");
  EXPECT_EQ(sent[0].arguments, nlohmann::json({{"vertices", {4, 0, 1}}}));
}

TEST(ToolPalette, CommitEndsTheRunningDeformationAsOneUndoStep) {
  UiHarness ui;
  ui.frame();
  EXPECT_TRUE(ui.click("Tools", "Commit (Enter)").events.empty())
      << "enabled with nothing to commit";
  ui.apply(command("deform", {{"apex", 0}, {"offset", {0.0, 0.1, 0.0}}}));
  ASSERT_NE(ui.session.deformation(), nullptr);
  const UiRequests requests = ui.click("Tools", "Commit (Enter)");
  ASSERT_EQ(commands(requests).size(), 1u);
  EXPECT_EQ(commands(requests)[0].name, "commit");
  ui.apply(requests);
  EXPECT_EQ(ui.session.deformation(), nullptr);
  EXPECT_EQ(ui.session.history().undo_count(), 1u);
}

TEST(FalloffPicker, ListsEveryFalloffAndChoosingOneSendsIt) {
  UiHarness ui;
  ui.click("Tools", "f(r) (F)");
  const std::string listed = ui.frame_text();
  for (const sculpt::Falloff falloff : sculpt::kFalloffs)
    EXPECT_NE(listed.find(std::string(sculpt::falloff_name(falloff))), std::string::npos)
        << sculpt::falloff_name(falloff);

  const UiRequests requests = ui.click("##Combo", "cusp");
  const std::vector<sculpt::CommandEvent> sent = commands(requests);
  ASSERT_EQ(sent.size(), 1u);
  EXPECT_EQ(sent[0].name, "falloff");
  EXPECT_EQ(sent[0].arguments, nlohmann::json({{"falloff", "cusp"}}));
  ui.apply(requests);
  EXPECT_EQ(ui.session.falloff(), sculpt::Falloff::cusp);
}

TEST(HistoryPanel, ListsTheUndoStepsAndClickingOneUndoesBackToIt) {
  UiHarness ui;
  ui.apply(command("select-all"));
  ui.apply(command("select-invert"));
  ui.apply(command("select", {{"vertices", {0, 1, 2}}}));
  const std::string text = ui.frame_text();
  // Each step shows its title, not the command's name.
  EXPECT_EQ(text.find("select-"), std::string::npos) << text;
  const size_t first = text.find("Select all");
  const size_t second = text.find("Invert selection");
  const size_t third = text.find("Select\n");
  ASSERT_NE(first, std::string::npos) << text;
  ASSERT_NE(second, std::string::npos);
  ASSERT_NE(third, std::string::npos);
  EXPECT_LT(first, second);
  EXPECT_LT(second, third);

  // Rows are one line apart; the first row is the oldest step.
  const ImVec2 start = ui.content_start("History/steps");
  const float row = ImGui::GetTextLineHeightWithSpacing();
  const UiRequests back = ui.click(ImVec2(start.x + 20.0f, start.y + row / 2.0f));
  ASSERT_EQ(commands(back).size(), 2u);
  for (const sculpt::CommandEvent& sent : commands(back))
    EXPECT_EQ(sent.name, "undo");
  ui.apply(back);
  EXPECT_EQ(ui.session.history().undo_count(), 1u);
  EXPECT_EQ(ui.session.history().redo_count(), 2u);

  // The third row is now the furthest redo.
  const UiRequests forward = ui.click(ImVec2(start.x + 20.0f, start.y + 2.5f * row));
  ASSERT_EQ(commands(forward).size(), 2u);
  ui.apply(forward);
  EXPECT_EQ(ui.session.history().undo_count(), 3u);
}

TEST(HistoryPanel, KeepsTheCurrentStepInView) {
  UiHarness ui;
  // Applies the commands, then reads the list's scroll once the panel has drawn them.
  auto scroll_after = [&ui](const char* name, int times) {
    for (int i = 0; i < times; ++i)
      ui.apply(command(name));
    ui.frame();
    ui.frame();
    return ui.vertical_scroll("History/steps");
  };
  ui.apply(command("select-all"));
  for (int i = 0; i < 19; ++i) {
    ui.apply(command("select-none"));
    ui.apply(command("select-all"));
  }
  // The newest step, the current one, is the last row: the list is scrolled to its end.
  UiHarness::Scroll scroll = scroll_after("select-none", 1);
  ASSERT_GT(scroll.max_y, 0.0f);
  EXPECT_FLOAT_EQ(scroll.y, scroll.max_y);

  // Undoing back to the first step brings the top of the list back into view.
  scroll = scroll_after("undo", 39);
  EXPECT_FLOAT_EQ(scroll.y, 0.0f);

  // Redoing half of them puts the current step in the middle: neither end.
  scroll = scroll_after("redo", 20);
  EXPECT_GT(scroll.y, 0.0f);
  EXPECT_LT(scroll.y, scroll.max_y);
}

TEST(HistoryPanel, UndoButtonSendsUndo) {
  UiHarness ui;
  ui.apply(command("select-all"));
  ui.frame();
  const UiRequests requests = ui.click("History", "Undo (Ctrl+Z)");
  ASSERT_EQ(commands(requests).size(), 1u);
  EXPECT_EQ(commands(requests)[0].name, "undo");
  ui.apply(requests);
  EXPECT_FALSE(ui.session.history().can_undo());
}

TEST(DevicePanel, ShowsTheDeviceAndItsAxisValues) {
  UiHarness ui;
  EXPECT_NE(ui.frame_text().find("no 6-DOF device"), std::string::npos);
  ui.device.connected = true;
  ui.device.description = "Spaceball 4000FLX on /dev/ttyUSB0";
  ui.device.axes = {1200, -800, 0, 7, 0, -35};
  ui.device.buttons = input::ButtonSet::from_mask(0b101);
  ui.device.button_count = 12;
  const std::string text = ui.frame_text();
  EXPECT_NE(text.find("Spaceball 4000FLX on /dev/ttyUSB0"), std::string::npos);
  for (const char* value : {"1200", "-800", "-35", "RZ"})
    EXPECT_NE(text.find(value), std::string::npos) << value;
  EXPECT_EQ(text.find("no 6-DOF device"), std::string::npos);
}

TEST(ButtonBindings, ShowTheSessionsBindingsAndChoosingOneSendsBindButton) {
  UiHarness ui;
  // Room for the whole list: at 1280x720 it scrolls under the other panels of its column.
  ui.resize(1920, 1080);
  ui.device.button_count = 4;
  ui.click("Device", "Button bindings");
  ui.frame();
  const std::string text = ui.frame_text();
  // A combo draws its value, then its label.
  for (const char* bound : {"dominant-axis Button 1", "translation-lock Button 2",
                            "rotation-lock Button 3", "none Button 4"})
    EXPECT_NE(text.find(bound), std::string::npos) << bound << " in\n" << text;

  ui.click("Button bindings", "Button 2");
  const UiRequests requests = ui.click("##Combo", "undo");
  const std::vector<sculpt::CommandEvent> sent = commands(requests);
  ASSERT_EQ(sent.size(), 1u);
  EXPECT_EQ(sent[0].name, "bind-button");
  EXPECT_EQ(sent[0].arguments, nlohmann::json({{"button", 2}, {"action", "undo"}}));
  ui.apply(requests);
  EXPECT_EQ(ui.session.button_actions()[1], sculpt::ButtonAction::undo);
}

TEST(ButtonBindings, ListTheButtonsPressedSoFarNotAll256) {
  UiHarness ui;
  // Room for the whole list: at 1280x720 it scrolls under the other panels of its column.
  ui.resize(1920, 1080);
  ui.device.button_count = 4;
  ui.device.buttons_seen.set(40);
  ui.device.buttons.set(175);
  ui.apply(command("bind-button", {{"button", 200}, {"action", "undo"}}));
  ui.click("Device", "Button bindings");
  ui.frame();
  const std::string text = ui.frame_text();
  for (const char* row : {"none Button 4", "none Button 40", "none Button 175", "undo Button 200"})
    EXPECT_NE(text.find(row), std::string::npos) << row << " in\n" << text;
  for (const char* row : {"Button 5", "Button 39", "Button 41", "Button 256"})
    EXPECT_EQ(text.find(row), std::string::npos) << row << " in\n" << text;

  ui.click("Button bindings", "Button 175");
  const UiRequests requests = ui.click("##Combo", "commit");
  const std::vector<sculpt::CommandEvent> sent = commands(requests);
  ASSERT_EQ(sent.size(), 1u);
  EXPECT_EQ(sent[0].arguments, nlohmann::json({{"button", 175}, {"action", "commit"}}));
}

TEST(NavigationPanel, FiltersGoToTheSession) {
  UiHarness ui;
  ui.apply(ui.click("Navigation", "Dominant axis only"));
  EXPECT_TRUE(ui.session.motion_settings().dominant_axis);
  ui.apply(ui.click("Navigation", "Rotation lock (move only)"));
  EXPECT_TRUE(ui.session.motion_settings().rotation_locked);
  ui.apply(ui.click("Navigation", "Reset view (Home)"));
}

TEST(ViewPanel, EverySettingGoesToTheSession) {
  UiHarness ui;
  ui.apply(ui.click("View", "Orthographic"));
  EXPECT_EQ(ui.session.chain().projection.kind, sculpt::ProjectionKind::orthographic);
  const UiRequests anaglyph = ui.click("View", "anaglyph");
  ASSERT_EQ(commands(anaglyph).size(), 1u);
  EXPECT_EQ(commands(anaglyph)[0].name, "view");
  EXPECT_EQ(commands(anaglyph)[0].arguments, nlohmann::json({{"stereo", "anaglyph"}}));
  ui.apply(anaglyph);
  EXPECT_EQ(ui.session.view().stereo, StereoMode::anaglyph);
  ui.apply(ui.click("View", "Wireframe (W)"));
  EXPECT_TRUE(ui.session.view().wireframe);
  ui.apply(ui.click("View", "matcap"));
  EXPECT_EQ(ui.session.view().lighting, Lighting::matcap);
  ui.apply(ui.click("View", "Pivot"));
  EXPECT_FALSE(ui.session.view().show_pivot);
}

class FilePanel : public ::testing::Test {
 protected:
  void SetUp() override {
    folder_ =
        std::filesystem::temp_directory_path() / ("ballmouse-ui-" + std::to_string(::getpid()));
    std::filesystem::create_directories(folder_);
    for (const char* name : {"a.obj", "b.PLY", "notes.txt", "take.jsonl"})
      std::ofstream(folder_ / name) << "\n";
  }
  void TearDown() override { std::filesystem::remove_all(folder_); }

  std::filesystem::path folder_;
};

TEST_F(FilePanel, ListsTheMeshesAndLogsOfTheFieldsFolder) {
  UiHarness ui;
  ui.state.file_path = (folder_ / "").string();
  const std::string text = ui.frame_text();
  for (const char* name : {"a.obj", "b.PLY", "take.jsonl"})
    EXPECT_NE(text.find(name), std::string::npos) << name;
  EXPECT_EQ(text.find("notes.txt"), std::string::npos);

  ui.click("File/folder", "a.obj");
  EXPECT_EQ(std::filesystem::path(ui.state.file_path), folder_ / "a.obj");
  const UiRequests requests = ui.click("File", "Open (Ctrl+O)");
  ASSERT_TRUE(requests.open);
  EXPECT_EQ(*requests.open, folder_ / "a.obj");
}

TEST_F(FilePanel, RecordingAndCapturesNeedTheRightKindOfPath) {
  UiHarness ui;
  ui.state.file_path = (folder_ / "a.obj").string();
  EXPECT_FALSE(ui.click("File", "Record session").start_recording);
  EXPECT_NE(ui.state.status.find(".jsonl"), std::string::npos);

  ui.state.file_path = (folder_ / "take2.jsonl").string();
  const UiRequests record = ui.click("File", "Record session");
  ASSERT_TRUE(record.start_recording);
  EXPECT_EQ(*record.start_recording, folder_ / "take2.jsonl");
  ui.recording = true;
  EXPECT_TRUE(ui.click("File", "Stop recording").stop_recording);

  ui.state.file_path = (folder_ / "shot.png").string();
  const UiRequests shot = ui.click("File", "Screenshot");
  ASSERT_TRUE(shot.screenshot);
  EXPECT_EQ(*shot.screenshot, folder_ / "shot.png");
}

TEST(StatsOverlay, ShowsFrameTimeLatencyAndTriangles) {
  UiHarness ui;
  ui.stats.frame_ms = 12.5;
  ui.stats.frame_ms_average = 10.0;
  ui.stats.input_latency_ms = 3.25;
  ui.stats.triangles = 100000;
  EXPECT_EQ(ui.frame_text().find("12.50 ms"), std::string::npos);
  ui.state.show_stats = true;
  ui.frame();  // a window that fits its contents shows from its second frame
  const std::string text = ui.frame_text();
  for (const char* figure : {"12.50 ms", "10.00 ms", "100.0 fps", "3.25 ms", "100000 triangles"})
    EXPECT_NE(text.find(figure), std::string::npos) << figure;
}

TEST(HelpOverlay, ListsTheShortcutsAndTheMethod) {
  UiHarness ui;
  ui.state.show_help = true;
  ui.frame();
  const std::string text = ui.frame_text();
  for (const char* line :
       {"Ctrl+Shift+Z", "F1 or ?", "Ctrl+S", "next decay function", "One hand on the 6-DOF ball"})
    EXPECT_NE(text.find(line), std::string::npos) << line;
}

}  // namespace
}  // namespace ballmouse::app::testing
