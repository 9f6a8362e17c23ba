#include "host/app/sculptor_options.h"

#include <charconv>

#include "host/input/source_options.h"
#include "host/sculpt/view_settings.h"

namespace ballmouse::app {
namespace {

bool parse_dimension(std::string_view text, int& value) {
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
  return error == std::errc() && end == text.data() + text.size() && value > 0 && value <= 16384;
}

void add_device_options(CLI::App& command, SculptorOptions& options) {
  const std::vector<CLI::Option*> devices =
      input::add_source_options(command, options.device, "--device-recording");
  CLI::Option* none =
      command.add_flag("--no-device", options.no_device, "Use no 6-DOF device, only the mouse");
  for (CLI::Option* device : devices)
    none->excludes(device);
}

// The options only the window carries out, as a usage error names them.
constexpr const char* kWindowOnly[][2] = {
    {"--screenshot", "--screenshot"},
    {"--screenshot-window", "--screenshot-window"},
    {"--stereo", "--stereo"},
    {"--eye-separation", "--eye-separation"},
    {"--projection", "--projection"},
    {"--shading", "--shading"},
    {"--lighting", "--lighting"},
    {"--wireframe", "--wireframe"},
    {"--overlays", "--overlays"},
    {"--turntable", "--turntable"},
    {"--frames", "--frames"},
    {"--size", "--size"},
    {"--exit-after-replay", "--exit-after-replay"},
    {"--out", "--out/--record"},
    {"--demo", "--demo"},
    {"--recovery-dir", "--recovery-dir"},
    {"--restore", "--restore"},
    {"--hid", "--hid"},
    {"--serial", "--serial"},
    {"--spacenav", "--spacenav"},
    {"--device-recording", "--device-recording"},
    {"--compressed", "--compressed"},
    {"--no-device", "--no-device"},
};

// The options that act when a scripted run ends; in an interactive window they would act on the
// first frame, before the user did anything.
constexpr const char* kAfterScript[] = {"--save", "--screenshot", "--screenshot-window",
                                        "--turntable"};

// The options that set how the view is drawn, each the session command it stands for: a
// choice of spellings, or (no choices) a number, or (flag) the argument set to true.
struct ViewOption {
  const char* option;
  const char* command;
  const char* key;
  std::vector<std::string> choices;
  bool flag;
  const char* help;
};

const std::vector<ViewOption>& view_options() {
  static const std::vector<ViewOption> options = {
      {"--stereo", "view", "stereo", {"off", "anaglyph", "side-by-side"}, false, "Stereo view"},
      {"--eye-separation",
       "view",
       "eye-separation",
       {},
       false,
       "Stereo eye separation in eye units (default 0.065)"},
      {"--projection",
       "projection",
       "kind",
       {"perspective", "orthographic"},
       false,
       "Projection of the view"},
      {"--shading", "view", "shading", {"smooth", "flat"}, false, "Shading of the surface"},
      {"--lighting", "view", "lighting", {"headlight", "matcap"}, false, "Lighting"},
      {"--wireframe", "view", "wireframe", {}, true, "Draw the wireframe over the surface"},
  };
  return options;
}

void add_view_options(CLI::App& command, SculptorOptions& options) {
  for (const ViewOption& view : view_options()) {
    auto send = [&options, &view](nlohmann::json value) {
      options.view_commands.push_back({view.command, {{view.key, std::move(value)}}});
    };
    if (view.flag) {
      command.add_flag_callback(
          view.option, [send] { send(true); }, view.help);
    } else if (view.choices.empty()) {
      command
          .add_option_function<double>(
              view.option, [send](double value) { send(value); }, view.help)
          ->check(CLI::Range(0.0, sculpt::kMaxEyeSeparation));
    } else {
      command
          .add_option_function<std::string>(
              view.option, [send](const std::string& value) { send(value); }, view.help)
          ->check(CLI::IsMember(view.choices));
    }
  }
  command.add_flag_callback(
      "--overlays",
      [&options] {
        options.overlays = true;
        options.view_commands.push_back(
            {"view", {{"selection", true}, {"deformation", true}, {"pivot", true}}});
      },
      "Draw the tool overlays (pivot cross, selection, apex), screenshots included");
}

bool given(const CLI::App& command, const std::string& name) {
  return command.get_option(name)->count() > 0;
}

}  // namespace

std::string mode_problem(const CLI::App& command, const SculptorOptions& options) {
  if (options.ascii && !options.save) return "--ascii does nothing without --save";
  if (options.timings && !options.headless)
    return "--timings does nothing without --headless: it times the headless replay";
  if (options.headless) {
    for (const auto& [name, shown] : kWindowOnly)
      if (given(command, name))
        return std::string(shown) + " does nothing with --headless: it needs the window";
    if (!options.replay) return "--headless needs --replay SESSION.jsonl";
    return {};
  }
  if (!options.scripted())
    for (const char* name : kAfterScript)
      if (given(command, name))
        return std::string(name) +
               " does nothing in an interactive window: it acts when a replay ends (add --replay, "
               "--demo or --exit-after-replay; to save your work, use Ctrl+S or the File panel)";
  if (options.open && options.demo)
    return "--open does nothing with --demo: the demo makes its own sphere";
  if (options.restore && (options.replay || options.demo))
    return std::string("--restore does nothing with ") + (options.demo ? "--demo" : "--replay") +
           ": a replay never starts from restored work";
  if (options.restore && options.scripted() && !options.recovery_dir)
    return "--restore with --exit-after-replay needs --recovery-dir: a scripted run never reads "
           "the user's recovery file";
  return {};
}

std::optional<WindowSize> parse_window_size(const std::string& text) {
  const size_t x = text.find('x');
  if (x == std::string::npos) return std::nullopt;
  WindowSize size;
  const std::string_view view(text);
  if (!parse_dimension(view.substr(0, x), size.width) ||
      !parse_dimension(view.substr(x + 1), size.height))
    return std::nullopt;
  return size;
}

void add_sculptor_options(CLI::App& command, SculptorOptions& options) {
  command.add_flag("--headless", options.headless,
                   "Run without a window: replay a session log and save the mesh");
  CLI::Option* replay =
      command.add_option("--replay", options.replay, "Session log to play (JSON lines)");
  command.add_option("--save", options.save,
                     "Write the mesh here after the replay (.obj, .off, .ply or .stl)");
  command.add_flag("--ascii", options.ascii, "Write --save as text PLY, STL or OFF");
  command.add_option("--timings", options.timings,
                     "With --headless: write how long each event of the replay took here, one "
                     "JSON line per event");
  command.add_option(
      "--screenshot", options.screenshot,
      "Write the final frame's 3D view as PNG after the replay (overlays only with --overlays)");
  command.add_option("--screenshot-window", options.screenshot_window,
                     "Write the final frame's whole window, interface included, as PNG");
  add_view_options(command, options);
  command.add_flag("--exit-after-replay", options.exit_after_replay,
                   "Play the replay as fast as frames allow, then save, capture and quit");
  command
      .add_option_function<std::string>(
          "--size",
          [&options](const std::string& text) {
            const std::optional<WindowSize> size = parse_window_size(text);
            if (!size) throw CLI::ValidationError("--size", "expected WxH, e.g. 1280x720");
            options.size = *size;
          },
          "Window size in window pixels, WxH (default 1280x720)")
      ->type_name("WxH");
  command.add_option("--out,--record", options.record, "Write the session log here while running");
  // A file that is missing or unreadable is checked when it is opened, before anything runs,
  // and fails the run (exit 1) as any bad mesh file does.
  command.add_option("--open", options.open,
                     "Start with this mesh, also the replay (.obj, .off, .ply or .stl)");
  command
      .add_flag("--demo", options.demo,
                "Play the bundled demo session: a penguin sculpted from a sphere")
      ->excludes(replay);
  CLI::Option* turntable = command.add_option(
      "--turntable", options.turntable,
      "After the replay, write a turntable of the object as numbered PNGs into this folder");
  command.add_option("--frames", options.turntable_frames, "Frames of the turntable (default 36)")
      ->check(CLI::Range(1, 3600))
      ->needs(turntable);
  add_device_options(command, options);
  command.add_option("--recovery-dir", options.recovery_dir,
                     "Keep the recovery file here instead of the user's state folder (also in "
                     "scripted runs)");
  command.add_flag("--restore", options.restore,
                   "Restore the work of a session that did not end cleanly, without asking");
  CLI::Option* list =
      command.add_flag("--list-session-commands", options.list_session_commands,
                       "Print the session log's commands and their arguments as JSON and exit");
  command
      .add_option("--format", options.listing_format,
                  "With --list-session-commands: json (default), or markdown for the command "
                  "tables of the session-log reference")
      ->check(CLI::IsMember({"json", "markdown"}))
      ->needs(list);
  // An option the chosen mode would ignore is a usage error, not a silent no-op.
  command.callback([&command, &options] {
    if (std::string problem = mode_problem(command, options); !problem.empty())
      throw CLI::ValidationError(problem);
  });
}

}  // namespace ballmouse::app
