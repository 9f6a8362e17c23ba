// The keyboard shortcuts: what each key asks of the session, that the session accepts it, and
// that no shortcut fires while a text field has the keyboard.
#include <GLFW/glfw3.h>
#include <gtest/gtest.h>

#include <algorithm>

#include "host/app/ui/ui_parts.h"
#include "host/sculpt/falloff.h"
#include "tests/ui/ui_harness.h"

namespace ballmouse::app::testing {
namespace {

using sculpt::kCtrl;
using sculpt::kShift;
using sculpt::Tool;

TEST(Shortcuts, UndoAndRedoKeysGoToTheSessionAsKeyEvents) {
  UiHarness ui;
  const struct {
    int key;
    uint8_t modifiers;
    const char* name;
  } cases[] = {
      {GLFW_KEY_Z, kCtrl, "z"}, {GLFW_KEY_Z, kCtrl | kShift, "z"}, {GLFW_KEY_Y, kCtrl, "y"}};
  for (const auto& [key, modifiers, name] : cases) {
    const UiRequests requests = ui.press(key, modifiers);
    ASSERT_EQ(requests.events.size(), 1u) << name;
    const std::vector<sculpt::KeyEvent> pressed = keys(requests);
    ASSERT_EQ(pressed.size(), 1u);
    EXPECT_EQ(pressed[0].key, name);
    EXPECT_EQ(pressed[0].modifiers, modifiers);
  }
}

TEST(Shortcuts, CtrlZUndoesAndCtrlYRedoesInTheSession) {
  UiHarness ui;
  ui.apply(ui.press(GLFW_KEY_A, kCtrl));
  ASSERT_EQ(ui.session.history().undo_count(), 1u);
  EXPECT_EQ(ui.session.selection().vertices[0], 1);

  ui.apply(ui.press(GLFW_KEY_Z, kCtrl));
  EXPECT_EQ(ui.session.history().undo_count(), 0u);
  EXPECT_EQ(ui.session.selection().vertices[0], 0);

  ui.apply(ui.press(GLFW_KEY_Y, kCtrl));
  EXPECT_EQ(ui.session.history().undo_count(), 1u);
  EXPECT_EQ(ui.session.selection().vertices[0], 1);
}

TEST(Shortcuts, ToolKeysChooseEachTool) {
  UiHarness ui;
  const struct {
    int key;
    const char* name;
    Tool tool;
  } cases[] = {{GLFW_KEY_S, "select", Tool::select},
               {GLFW_KEY_D, "deform", Tool::deform},
               {GLFW_KEY_C, "create", Tool::create},
               {GLFW_KEY_P, "pivot", Tool::pivot},
               {GLFW_KEY_N, "navigate", Tool::navigate}};
  for (const auto& [key, name, tool] : cases) {
    const UiRequests requests = ui.press(key);
    const std::vector<sculpt::CommandEvent> sent = commands(requests);
    ASSERT_EQ(sent.size(), 1u) << name;
    EXPECT_EQ(sent[0].name, "tool");
    EXPECT_EQ(sent[0].arguments, nlohmann::json({{"tool", name}}));
    ui.apply(requests);
    EXPECT_EQ(ui.session.tool(), tool) << name;
  }
}

TEST(Shortcuts, FCyclesThroughEveryFalloffAndShiftFGoesBack) {
  UiHarness ui;
  ASSERT_EQ(ui.session.falloff(), sculpt::kFalloffs[0]);
  for (size_t i = 1; i <= sculpt::kFalloffs.size(); ++i) {
    const UiRequests requests = ui.press(GLFW_KEY_F);
    const std::vector<sculpt::CommandEvent> sent = commands(requests);
    ASSERT_EQ(sent.size(), 1u);
    const sculpt::Falloff expected = sculpt::kFalloffs[i % sculpt::kFalloffs.size()];
    EXPECT_EQ(sent[0].name, "falloff");
    EXPECT_EQ(sent[0].arguments["falloff"], sculpt::falloff_name(expected));
    ui.apply(requests);
    EXPECT_EQ(ui.session.falloff(), expected);
  }
  ui.apply(ui.press(GLFW_KEY_F, kShift));
  EXPECT_EQ(ui.session.falloff(), sculpt::kFalloffs.back());
}

TEST(Shortcuts, SelectionKeysEditTheSelectionOfTheChosenElement) {
  UiHarness ui;
  ui.apply(ui.press(GLFW_KEY_3));
  EXPECT_EQ(ui.session.element(), sculpt::Element::face);
  ui.apply(ui.press(GLFW_KEY_A, kCtrl));
  const auto& faces = ui.session.selection().faces;
  EXPECT_EQ(std::count(faces.begin(), faces.end(), 1), static_cast<long>(faces.size()));
  EXPECT_EQ(
      std::count(ui.session.selection().vertices.begin(), ui.session.selection().vertices.end(), 1),
      0);
  ui.apply(ui.press(GLFW_KEY_I, kCtrl));
  EXPECT_EQ(std::count(faces.begin(), faces.end(), 1), 0);
  ui.apply(ui.press(GLFW_KEY_Z, kCtrl));
  EXPECT_EQ(std::count(faces.begin(), faces.end(), 1), static_cast<long>(faces.size()));
  ui.apply(ui.press(GLFW_KEY_A, sculpt::kAlt));
  EXPECT_EQ(std::count(faces.begin(), faces.end(), 1), 0);
}

TEST(Shortcuts, EnterCommitsAndEscapeCancelsThroughTheSessionKeys) {
  UiHarness ui;
  const UiRequests enter = ui.press(GLFW_KEY_ENTER);
  ASSERT_EQ(keys(enter).size(), 1u);
  EXPECT_EQ(keys(enter)[0].key, "enter");
  ui.apply(enter);
  const UiRequests escape = ui.press(GLFW_KEY_ESCAPE);
  ASSERT_EQ(keys(escape).size(), 1u);
  EXPECT_EQ(keys(escape)[0].key, "escape");
  ui.apply(escape);
  const UiRequests del = ui.press(GLFW_KEY_DELETE);
  ASSERT_EQ(keys(del).size(), 1u);
  EXPECT_EQ(keys(del)[0].key, "delete");
}

TEST(Shortcuts, NothingFiresWhileThePathFieldHasTheKeyboard) {
  UiHarness ui;
  EXPECT_TRUE(ui.press(GLFW_KEY_L, kCtrl).events.empty());
  ui.frame();
  ui.frame();
  ASSERT_TRUE(ui_wants_keyboard());

  EXPECT_TRUE(ui.press(GLFW_KEY_S).events.empty());
  EXPECT_TRUE(ui.press(GLFW_KEY_Z, kCtrl).events.empty());
  EXPECT_TRUE(ui.press(GLFW_KEY_DELETE).events.empty());
  ui.type('m');
  EXPECT_EQ(ui.state.file_path, "m");

  // Escape leaves the field (ImGui's own use of the key), then shortcuts work again.
  EXPECT_TRUE(ui.press(GLFW_KEY_ESCAPE).events.empty());
  ui.frame();
  EXPECT_FALSE(ui_wants_keyboard());
  EXPECT_EQ(commands(ui.press(GLFW_KEY_S)).size(), 1u);
}

TEST(Shortcuts, CtrlSSavesToThePathFieldOrAsksForAMeshPath) {
  UiHarness ui;
  UiRequests requests = ui.press(GLFW_KEY_S, kCtrl);
  EXPECT_FALSE(requests.save);
  EXPECT_NE(ui.state.status.find("type the path of a mesh"), std::string::npos);
  ui.frame();
  EXPECT_TRUE(ui_wants_keyboard());

  ui.press(GLFW_KEY_ESCAPE);
  ui.frame();
  ui.state.file_path = "notes.txt";
  requests = ui.press(GLFW_KEY_S, kCtrl);
  EXPECT_FALSE(requests.save);
  EXPECT_NE(ui.state.status.find("not a mesh file"), std::string::npos);

  ui.press(GLFW_KEY_ESCAPE);
  ui.frame();
  ui.state.file_path = "out/figure.ply";
  requests = ui.press(GLFW_KEY_S, kCtrl);
  ASSERT_TRUE(requests.save);
  EXPECT_EQ(*requests.save, std::filesystem::path("out/figure.ply"));
  EXPECT_TRUE(requests.events.empty());
}

TEST(Shortcuts, CtrlOOpensThePathFieldsMesh) {
  UiHarness ui;
  ui.state.file_path = "head.obj";
  const UiRequests requests = ui.press(GLFW_KEY_O, kCtrl);
  ASSERT_TRUE(requests.open);
  EXPECT_EQ(*requests.open, std::filesystem::path("head.obj"));
}

TEST(Shortcuts, F1AndQuestionMarkToggleHelpAndEscapeClosesIt) {
  UiHarness ui;
  ui.press(GLFW_KEY_F1);
  EXPECT_TRUE(ui.state.show_help);
  ui.press(GLFW_KEY_F1);
  EXPECT_FALSE(ui.state.show_help);
  ui.type('?');
  EXPECT_TRUE(ui.state.show_help);
  // Closing the help must not cancel the user's deformation.
  EXPECT_TRUE(ui.press(GLFW_KEY_ESCAPE).events.empty());
  EXPECT_FALSE(ui.state.show_help);
}

TEST(Shortcuts, F2TogglesTheFrameStats) {
  UiHarness ui;
  ui.press(GLFW_KEY_F2);
  EXPECT_TRUE(ui.state.show_stats);
  ui.press(GLFW_KEY_F2);
  EXPECT_FALSE(ui.state.show_stats);
}

// Refusals (nothing to delete, nothing to undo) are the document's answer; a failure would mean
// the interface spelled a command or key wrongly.
TEST(Shortcuts, EveryEventTheKeysSendIsWellFormedForSessionApply) {
  UiHarness ui;
  size_t sent = 0;
  for (const Shortcut& shortcut : shortcuts()) {
    for (const sculpt::SessionEvent& event : ui.press(shortcut.key, shortcut.modifiers).events) {
      EXPECT_NE(ui.session.apply(event).kind, sculpt::ApplyResult::Kind::failed)
          << shortcut.keys << ": " << sculpt::format_session_event(event);
      ++sent;
    }
    ui.state.show_help = false;
    ui.state.focus_path_field = false;
  }
  EXPECT_GE(sent, 20u);
}

}  // namespace
}  // namespace ballmouse::app::testing
