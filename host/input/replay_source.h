// A recording (recording.h) played back as a source, with its original timing: each event comes
// out when its "t" has passed since the first poll() or wait(), stamped with that moment.
#pragma once

#include <string>
#include <vector>

#include "host/input/recording.h"
#include "host/input/source.h"

namespace ballmouse::input {

class ReplaySource : public Source {
 public:
  // Reads the whole file now. Throws RecordingError naming the file and the line at fault, or
  // when the file cannot be read.
  explicit ReplaySource(const std::string& path);
  // `name` is what describe() shows.
  ReplaySource(std::vector<RecordedEvent> events, std::string name);

  std::string describe() const override;
  // false once every event has been handed over (and nothing was appended by this call).
  bool poll(std::vector<InputEvent>& out) override;
  bool wait(std::vector<InputEvent>& out, std::chrono::milliseconds timeout) override;

 private:
  void start_if_needed();

  std::vector<RecordedEvent> events_;
  std::string name_;
  std::size_t next_ = 0;
  bool started_ = false;
  Clock::time_point start_{};
};

}  // namespace ballmouse::input
