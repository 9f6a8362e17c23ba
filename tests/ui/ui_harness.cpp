#include "tests/ui/ui_harness.h"

#include <GLFW/glfw3.h>
#include <gtest/gtest.h>
#include <imgui_internal.h>

#include <algorithm>
#include <cmath>
#include <utility>

namespace ballmouse::app::testing {
namespace {

// The mapping ImGui_ImplGlfw_Init writes, for the keys the text field itself uses.
void map_keys_as_glfw_backend(ImGuiIO& io) {
  io.KeyMap[ImGuiKey_Tab] = GLFW_KEY_TAB;
  io.KeyMap[ImGuiKey_LeftArrow] = GLFW_KEY_LEFT;
  io.KeyMap[ImGuiKey_RightArrow] = GLFW_KEY_RIGHT;
  io.KeyMap[ImGuiKey_UpArrow] = GLFW_KEY_UP;
  io.KeyMap[ImGuiKey_DownArrow] = GLFW_KEY_DOWN;
  io.KeyMap[ImGuiKey_Home] = GLFW_KEY_HOME;
  io.KeyMap[ImGuiKey_End] = GLFW_KEY_END;
  io.KeyMap[ImGuiKey_Delete] = GLFW_KEY_DELETE;
  io.KeyMap[ImGuiKey_Backspace] = GLFW_KEY_BACKSPACE;
  io.KeyMap[ImGuiKey_Enter] = GLFW_KEY_ENTER;
  io.KeyMap[ImGuiKey_Escape] = GLFW_KEY_ESCAPE;
  io.KeyMap[ImGuiKey_KeyPadEnter] = GLFW_KEY_KP_ENTER;
  io.KeyMap[ImGuiKey_A] = GLFW_KEY_A;
  io.KeyMap[ImGuiKey_C] = GLFW_KEY_C;
  io.KeyMap[ImGuiKey_V] = GLFW_KEY_V;
  io.KeyMap[ImGuiKey_X] = GLFW_KEY_X;
  io.KeyMap[ImGuiKey_Y] = GLFW_KEY_Y;
  io.KeyMap[ImGuiKey_Z] = GLFW_KEY_Z;
}

void hold_modifiers(ImGuiIO& io, uint8_t modifiers) {
  io.KeyCtrl = (modifiers & sculpt::kCtrl) != 0;
  io.KeyShift = (modifiers & sculpt::kShift) != 0;
  io.KeyAlt = (modifiers & sculpt::kAlt) != 0;
  io.KeySuper = false;
}

bool same_uv(const ImVec2& a, float u, float v) {
  return a.x == u && a.y == v;
}

// The glyph whose quad starts at vertex i of the list (ImDrawList::PrimRectUV: corners a,
// (c.x, a.y), c, (a.x, c.y)), if it is one.
const ImFontGlyph* glyph_at(const ImDrawList& list, int i, const ImFont& font) {
  if (i + 3 >= list.VtxBuffer.Size) return nullptr;
  const ImDrawVert* v = &list.VtxBuffer[i];
  for (const ImFontGlyph& glyph : font.Glyphs)
    if (glyph.Visible && same_uv(v[0].uv, glyph.U0, glyph.V0) &&
        same_uv(v[1].uv, glyph.U1, glyph.V0) && same_uv(v[2].uv, glyph.U1, glyph.V1))
      return &glyph;
  return nullptr;
}

// The text of one window's draw list, in drawing order: a space where glyphs leave a gap, a
// line break where the baseline moves.
std::string text_of(const ImDrawList& list, const ImFont& font) {
  std::string text;
  ImVec2 last(-1.0f, -1.0f);
  for (int i = 0; i < list.VtxBuffer.Size; ++i) {
    const ImFontGlyph* glyph = glyph_at(list, i, font);
    if (glyph == nullptr) continue;
    const ImVec2 at = list.VtxBuffer[i].pos;
    if (!text.empty()) {
      if (std::abs(at.y - glyph->Y0 - last.y) > 1.0f)
        text += '\n';
      else if (at.x - glyph->X0 > last.x + 1.5f)
        text += ' ';
    }
    text += static_cast<char>(glyph->Codepoint);
    last = ImVec2(at.x - glyph->X0 + glyph->AdvanceX, at.y - glyph->Y0);
    i += 3;
  }
  return text;
}

// The requests of a later frame after those of an earlier one.
void append(UiRequests& into, UiRequests&& from) {
  for (sculpt::SessionEvent& event : from.events)
    into.events.push_back(std::move(event));
  for (auto field : {&UiRequests::open, &UiRequests::save, &UiRequests::start_recording,
                     &UiRequests::replay, &UiRequests::screenshot, &UiRequests::turntable})
    if (from.*field) into.*field = from.*field;
  into.stop_recording = into.stop_recording || from.stop_recording;
  into.quit = into.quit || from.quit;
}

}  // namespace

UiHarness::UiHarness() : context_(ImGui::CreateContext()) {
  ImGuiIO& io = ImGui::GetIO();
  io.DisplaySize = ImVec2(1280.0f, 720.0f);
  io.DeltaTime = 1.0f / 60.0f;
  io.IniFilename = nullptr;
  map_keys_as_glfw_backend(io);
  unsigned char* pixels = nullptr;
  int width = 0;
  int height = 0;
  io.Fonts->GetTexDataAsRGBA32(&pixels, &width, &height);
  apply(sculpt::SessionEvent{std::nullopt, sculpt::ViewportEvent{1280, 720}});
  apply(command("primitive", {{"shape", "icosphere"}, {"level", 1}}));
  // The panels appear (each taking the focus as it does) and fit their contents, which ImGui
  // measures in the first frame and applies in the second, before the user acts.
  frame();
  frame();
}

UiHarness::~UiHarness() {
  ImGui::DestroyContext(context_);
}

void UiHarness::resize(int width, int height) {
  ImGui::GetIO().DisplaySize = ImVec2(static_cast<float>(width), static_cast<float>(height));
  apply(sculpt::SessionEvent{std::nullopt, sculpt::ViewportEvent{width, height}});
  for (int i = 0; i < 8; ++i)
    frame();
}

UiRequests UiHarness::frame() {
  ImGui::NewFrame();
  UiRequests requests;
  draw_sculptor_ui(UiInputs{session, device, stats, recording, std::exchange(key_presses_, {})},
                   state, requests);
  ImGui::Render();
  return requests;
}

std::string UiHarness::frame_text() {
  frame();
  return drawn_text();
}

UiRequests UiHarness::press(int key, uint8_t modifiers) {
  ImGuiIO& io = ImGui::GetIO();
  hold_modifiers(io, modifiers);
  io.KeysDown[key] = true;
  key_presses_.push_back({key, modifiers});
  UiRequests requests = frame();
  io.KeysDown[key] = false;
  append(requests, frame());
  hold_modifiers(io, 0);
  return requests;
}

UiRequests UiHarness::type(char character) {
  ImGui::GetIO().AddInputCharacter(static_cast<unsigned>(character));
  return frame();
}

UiRequests UiHarness::click(ImVec2 point) {
  ImGuiIO& io = ImGui::GetIO();
  io.MousePos = point;
  UiRequests requests = frame();
  io.MouseDown[0] = true;
  append(requests, frame());
  io.MouseDown[0] = false;
  append(requests, frame());
  return requests;
}

void UiHarness::apply(const UiRequests& requests) {
  for (const sculpt::SessionEvent& event : requests.events)
    apply(event);
}

void UiHarness::apply(const sculpt::SessionEvent& event) {
  const sculpt::ApplyResult result = session.apply(event);
  EXPECT_EQ(result.kind, sculpt::ApplyResult::Kind::done)
      << sculpt::format_session_event(event) << ": " << result.message;
}

namespace {

ImGuiWindow* drawn_window(const std::string& name_prefix) {
  for (ImGuiWindow* window : GImGui->Windows)
    if (std::string(window->Name).rfind(name_prefix, 0) == 0 && window->Active) return window;
  return nullptr;
}

}  // namespace

std::optional<ImVec2> UiHarness::locate(const std::string& window_name_prefix, const char* label) {
  // A window the last input opened is measured in one frame and shown in the next.
  frame();
  frame();
  ImGuiWindow* window = drawn_window(window_name_prefix);
  if (window == nullptr) return std::nullopt;
  const ImGuiID id = window->GetID(label);
  const ImVec2 origin = window->Pos;
  const ImVec2 size = window->Size;
  auto hovers = [&](const ImVec2& point) {
    ImGui::GetIO().MousePos = point;
    frame();
    return GImGui->HoveredId == id;
  };
  // A panel taller than the window leaves shows its contents scrolled, a page at a time, as the
  // user scrolls it to the widget.
  const float scroll_max = window->ScrollMax.y;
  for (float scroll = 0.0f; scroll <= scroll_max + size.y / 2.0f; scroll += size.y / 2.0f) {
    ImGui::SetScrollY(window, std::min(scroll, scroll_max));
    frame();
    // Most widgets span the window; a coarse pass finds them, a fine one the narrow ones.
    for (const float step : {size.x / 4.0f, 6.0f}) {
      for (float y = origin.y + 2.0f; y < origin.y + size.y; y += 3.0f)
        for (float x = origin.x + step / 2.0f; x < origin.x + size.x; x += step)
          if (hovers(ImVec2(x, y))) return ImVec2(x, y);
    }
  }
  return std::nullopt;
}

UiRequests UiHarness::click(const std::string& window_name_prefix, const char* label) {
  const std::optional<ImVec2> point = locate(window_name_prefix, label);
  if (!point) {
    ADD_FAILURE() << "no widget \"" << label << "\" in window " << window_name_prefix;
    return {};
  }
  return click(*point);
}

std::string UiHarness::drawn_text() const {
  const ImDrawData* data = ImGui::GetDrawData();
  const ImFont& font = *ImGui::GetIO().Fonts->Fonts[0];
  std::string text;
  for (int n = 0; n < data->CmdListsCount; ++n)
    text += text_of(*data->CmdLists[n], font) + "\n";
  return text;
}

ImVec2 UiHarness::content_start(const std::string& window_name_prefix) const {
  if (const ImGuiWindow* window = drawn_window(window_name_prefix))
    return window->DC.CursorStartPos;
  ADD_FAILURE() << "no window named " << window_name_prefix;
  return ImVec2(-1.0f, -1.0f);
}

UiHarness::Scroll UiHarness::vertical_scroll(const std::string& window_name_prefix) const {
  if (const ImGuiWindow* window = drawn_window(window_name_prefix))
    return Scroll{window->Scroll.y, window->ScrollMax.y};
  ADD_FAILURE() << "no window named " << window_name_prefix;
  return {};
}

std::vector<sculpt::CommandEvent> commands(const UiRequests& requests) {
  std::vector<sculpt::CommandEvent> found;
  for (const sculpt::SessionEvent& event : requests.events)
    if (const auto* command = std::get_if<sculpt::CommandEvent>(&event.input))
      found.push_back(*command);
  return found;
}

std::vector<sculpt::KeyEvent> keys(const UiRequests& requests) {
  std::vector<sculpt::KeyEvent> found;
  for (const sculpt::SessionEvent& event : requests.events)
    if (const auto* key = std::get_if<sculpt::KeyEvent>(&event.input)) found.push_back(*key);
  return found;
}

sculpt::SessionEvent command(std::string name, nlohmann::json arguments) {
  return sculpt::SessionEvent{std::nullopt,
                              sculpt::CommandEvent{std::move(name), std::move(arguments)}};
}

}  // namespace ballmouse::app::testing
