#include "host/input/serial_worker.h"

#include <poll.h>

namespace ballmouse::input {

namespace {

constexpr std::chrono::milliseconds kReopenInterval{1000};

int milliseconds_until(Clock::time_point deadline) {
  const auto left =
      std::chrono::duration_cast<std::chrono::milliseconds>(deadline - Clock::now()).count();
  return left < 0 ? 0 : static_cast<int>(left);
}

}  // namespace

SerialWorker::SerialWorker(const std::string& port, bool compressed)
    : name_(port), session_(port, compressed) {}

int SerialWorker::step(std::vector<InputEvent>& events) {
  const Clock::time_point now = Clock::now();
  if (!port_.is_open() && now >= next_open_) open(now, events);
  if (!port_.is_open()) return milliseconds_until(next_open_);

  session_.update(now, actions_, events);
  for (const PortAction& action : actions_) {
    const bool done = action.kind == PortAction::Kind::set_line ? port_.set_line(action.line)
                                                                : port_.write(action.bytes);
    if (!done) {
      lose(port_.last_error(), events);
      break;
    }
  }
  actions_.clear();
  return port_.is_open() ? static_cast<int>(session_.tick().count())
                         : milliseconds_until(next_open_);
}

void SerialWorker::service(short revents, std::vector<InputEvent>& events) {
  received_.clear();
  const bool read = port_.read_available(received_);
  session_.receive(received_, Clock::now(), events);
  if (!read) {
    lose(port_.last_error(), events);
  } else if (revents & (POLLHUP | POLLERR | POLLNVAL)) {
    lose("the port hung up (device unplugged?)", events);
  }
}

void SerialWorker::open(Clock::time_point now, std::vector<InputEvent>& events) {
  if (port_.open(name_)) {
    open_error_.clear();
    session_.start(now);
    return;
  }
  next_open_ = now + kReopenInterval;
  // A port that stays absent is reported once, not every second.
  if (port_.last_error() == open_error_) return;
  open_error_ = port_.last_error();
  InputEvent error;
  error.kind = InputEvent::Kind::error;
  error.time = now;
  error.message = "cannot open " + name_ + ": " + open_error_ + "; trying again every second";
  events.push_back(std::move(error));
}

void SerialWorker::lose(const std::string& reason, std::vector<InputEvent>& events) {
  const Clock::time_point now = Clock::now();
  session_.port_lost(reason, now, events);
  port_.close();
  open_error_.clear();
  next_open_ = now + kReopenInterval;
}

}  // namespace ballmouse::input
