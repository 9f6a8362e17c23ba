#include "host/app/recovery_store.h"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <array>
#include <cerrno>
#include <cstring>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "host/common/atomic_file.h"
#include "host/sculpt/save_mesh.h"

namespace ballmouse::app {
namespace {

constexpr const char* kEventsFile = "recovery.jsonl";
constexpr const char* kMeshFile = "mesh.ply";
// A copy of mesh.ply that a restored document loads, so later saves of mesh.ply never change
// what its events replay to.
constexpr const char* kBaseMeshFile = "base.ply";

// Saving writes a file outside the document; restoring must not write it again, only commit
// the deformation as the save did.
sculpt::SessionEvent without_file_writes(const sculpt::SessionEvent& event) {
  const auto* command = std::get_if<sculpt::CommandEvent>(&event.input);
  if (command == nullptr || command->name != "save") return event;
  return sculpt::SessionEvent{event.time, sculpt::CommandEvent{"commit", {}}};
}

// Work saved during a drag ends on its press: release what is held, as the user did, so that
// the first mouse move after the restore does not carry on the drag with no button down. Work
// saved during a push of the device ends with its values held, which would turn the object on.
void end_gestures(Document& document, std::vector<std::string>& notices) {
  bool ended = false;
  for (const auto button :
       {sculpt::MouseButton::left, sculpt::MouseButton::right, sculpt::MouseButton::middle}) {
    if (!document.session().pressed(button)) continue;
    document.apply({std::nullopt, sculpt::ReleaseEvent{button}});
    ended = true;
  }
  if (ended) notices.push_back("the work was saved during a drag: the drag is ended");
  // The rest packet's period is the time the frames already applied: the object stays put.
  if (document.session().held_motion() != std::array<int16_t, 6>{}) {
    const double acted = document.session().held_seconds_applied();
    document.apply({std::nullopt, sculpt::MotionEvent{{}, acted}});
    notices.push_back("the work was saved while the device was pushed: the push is ended");
  }
}

std::string replay_events(std::istream& file, Document& document) {
  std::string line;
  if (!std::getline(file, line)) return "the recovery file is empty";
  const nlohmann::json header = nlohmann::json::parse(line, nullptr, false);
  if (!header.is_object() || !header.contains("base") || !header["base"].is_string())
    return "the recovery file has no header";
  document.start_over(header["base"].get<std::string>());
  size_t number = 1;
  while (std::getline(file, line)) {
    ++number;
    sculpt::SessionEvent event;
    if (std::string error = sculpt::parse_session_event(line, event); !error.empty())
      return "line " + std::to_string(number) + ": " + error;
    const sculpt::ApplyResult applied = document.apply(without_file_writes(event));
    if (applied.kind == sculpt::ApplyResult::Kind::failed)
      return "line " + std::to_string(number) + ": " + applied.message;
  }
  return {};
}

}  // namespace

RecoveryStore::~RecoveryStore() {
  if (lock_ >= 0) ::close(lock_);
}

bool RecoveryStore::open(const std::filesystem::path& directory, std::string& error) {
  std::error_code code;
  std::filesystem::create_directories(directory, code);
  if (code) {
    error = "cannot create the recovery folder '" + directory.string() + "': " + code.message();
    return false;
  }
  const std::filesystem::path lock_path = directory / "lock";
  lock_ = ::open(lock_path.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
  if (lock_ < 0) {
    error = "cannot open '" + lock_path.string() + "': " + std::strerror(errno);
    return false;
  }
  if (::flock(lock_, LOCK_EX | LOCK_NB) != 0) {
    error = "another ballmouse-sculpt keeps its recovery file in '" + directory.string() +
            "'; this one keeps none";
    ::close(lock_);
    lock_ = -1;
    return false;
  }
  directory_ = directory;
  return true;
}

bool RecoveryStore::has_work() const {
  std::error_code ignored;
  return lock_ >= 0 && std::filesystem::exists(directory_ / kEventsFile, ignored);
}

std::string RecoveryStore::restore(Document& document, std::vector<std::string>& notices) {
  // What failed to restore leaves the new document the start began with.
  const std::filesystem::path base = document.base_directory();
  std::ifstream events(directory_ / kEventsFile);
  std::string why_not_events = events ? replay_events(events, document) : "it cannot be read";
  if (why_not_events.empty()) {
    end_gestures(document, notices);
    return {};
  }

  std::error_code code;
  std::filesystem::copy_file(directory_ / kMeshFile, directory_ / kBaseMeshFile,
                             std::filesystem::copy_options::overwrite_existing, code);
  if (code) {
    document.start_over(base);
    return set_aside("cannot restore: the events (" + why_not_events + ") and the mesh failed");
  }
  document.start_over(directory_);
  nlohmann::json arguments = {{"path", (directory_ / kBaseMeshFile).string()}};
  const sculpt::ApplyResult loaded =
      document.apply({std::nullopt, sculpt::CommandEvent{"load", std::move(arguments)}});
  if (loaded.kind != sculpt::ApplyResult::Kind::done) {
    document.start_over(base);
    return set_aside("cannot restore the mesh: " + loaded.message);
  }
  notices.push_back("restored the mesh only; the session's events could not be replayed (" +
                    why_not_events + ")");
  return {};
}

std::string RecoveryStore::save(const Document& document) {
  std::ostringstream text;
  text << nlohmann::json{{"ballmouse-recovery", 1}, {"base", document.base_directory().string()}}
              .dump()
       << '\n';
  for (const sculpt::SessionEvent& event : document.history())
    text << sculpt::format_session_event(event) << '\n';
  std::vector<std::string> ignored_notices;
  if (std::string error = sculpt::save_mesh(document.session().mesh_arrays(),
                                            directory_ / kMeshFile, {}, ignored_notices);
      !error.empty())
    return error;
  return write_file_atomically(directory_ / kEventsFile, text.str());
}

std::string RecoveryStore::set_aside(const std::string& why) {
  std::error_code code;
  std::filesystem::path aside;
  for (int n = 1; aside.empty() || std::filesystem::exists(aside, code); ++n)
    aside = directory_ / ("unrestorable-" + std::to_string(n));
  std::filesystem::create_directory(aside, code);
  for (const char* name : {kEventsFile, kMeshFile}) {
    if (!code && std::filesystem::exists(directory_ / name, code))
      std::filesystem::rename(directory_ / name, aside / name, code);
  }
  if (code) {
    remove();
    return why + "; setting the recovery files aside failed (" + code.message() +
           "), so they are removed";
  }
  std::filesystem::remove(directory_ / kBaseMeshFile, code);
  return why + "; the recovery files are set aside in '" + aside.string() + "'";
}

void RecoveryStore::remove() {
  std::error_code ignored;
  for (const char* name : {kEventsFile, kMeshFile, kBaseMeshFile})
    std::filesystem::remove(directory_ / name, ignored);
}

}  // namespace ballmouse::app
