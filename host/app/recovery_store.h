// The recovery file: the work of an interactive session, kept in a folder so that a crash or a
// kill loses nothing. recovery.jsonl holds the document's base folder and every event that made
// the document (replayed to restore it exactly: view, selection and undo history too);
// mesh.ply the mesh itself, restored when the events cannot be replayed (a file they load is
// gone). Both are replaced atomically; a clean exit removes them.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "host/app/document.h"

namespace ballmouse::app {

class RecoveryStore {
 public:
  RecoveryStore() = default;
  ~RecoveryStore();
  RecoveryStore(const RecoveryStore&) = delete;
  RecoveryStore& operator=(const RecoveryStore&) = delete;

  /// Creates the folder and locks it, so that a second sculptor running at the same time
  /// leaves this one's recovery file alone.
  ///
  /// @param[out] error  why the folder cannot be used
  bool open(const std::filesystem::path& directory, std::string& error);

  /// Whether a session that did not end cleanly left work here.
  bool has_work() const;

  /// Makes the document the recovered work.
  ///
  /// @param[out] notices  what the user should know (e.g. that only the mesh came back)
  /// @return why nothing could be restored, or empty; then the files that could not be
  ///         restored are set aside in a folder beside them (named in the message), so the next
  ///         start neither offers them again nor overwrites them
  std::string restore(Document& document, std::vector<std::string>& notices);

  /// Writes the document's events and mesh.
  ///
  /// @return why it failed, or empty
  std::string save(const Document& document);

  /// Removes the recovery files: the work is safe (clean exit) or was declined.
  void remove();

  const std::filesystem::path& directory() const { return directory_; }

 private:
  /// Moves the recovery files into a new folder beside them; `why` with where they went.
  std::string set_aside(const std::string& why);

  std::filesystem::path directory_;
  int lock_ = -1;
};

}  // namespace ballmouse::app
