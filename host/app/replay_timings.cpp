#include "host/app/replay_timings.h"

#include <nlohmann/json.hpp>

namespace ballmouse::sculpt {
namespace {

constexpr size_t kFlushBytes = 64 * 1024;

std::string missing_folder(const std::filesystem::path& path) {
  const std::filesystem::path folder = std::filesystem::absolute(path).parent_path();
  std::error_code error;
  if (std::filesystem::is_directory(path, error))
    return "cannot write '" + path.string() + "': it is a folder";
  if (!std::filesystem::is_directory(folder, error))
    return "cannot write '" + path.string() + "': the folder '" + folder.string() +
           "' does not exist";
  return {};
}

}  // namespace

std::string replay_timing_line(size_t line, const SessionEvent& event, const ApplyResult& applied,
                               std::chrono::steady_clock::duration took) {
  const nlohmann::json formatted = nlohmann::json::parse(format_session_event(event));
  nlohmann::ordered_json timing = {{"line", line}, {"ev", formatted.at("ev")}};
  if (const auto* command = std::get_if<CommandEvent>(&event.input)) timing["name"] = command->name;
  timing["outcome"] = applied.kind == ApplyResult::Kind::refused ? "refused" : "done";
  timing["ms"] = std::chrono::duration<double, std::milli>(took).count();
  return timing.dump();
}

ReplayTimingFile::ReplayTimingFile(const std::filesystem::path& path)
    : file_(path), error_(missing_folder(path)) {
  if (error_.empty()) error_ = file_.error();
}

AppliedEventObserver ReplayTimingFile::observer() {
  return [this](size_t line, const SessionEvent& event, const ApplyResult& applied,
                std::chrono::steady_clock::duration took) {
    pending_ += replay_timing_line(line, event, applied, took);
    pending_ += '\n';
    if (pending_.size() >= kFlushBytes) flush();
  };
}

void ReplayTimingFile::flush() {
  if (!file_.write(pending_) && error_.empty()) error_ = file_.error();
  pending_.clear();
}

std::string ReplayTimingFile::commit() {
  flush();
  if (!error_.empty()) return error_;
  error_ = file_.commit();
  return error_;
}

}  // namespace ballmouse::sculpt
