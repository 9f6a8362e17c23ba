#include "serial_source.h"

#include <poll.h>
#include <sys/eventfd.h>
#include <unistd.h>

#include <cerrno>
#include <system_error>

#include "host/input/serial_port.h"
#include "host/input/serial_session.h"

namespace ballmouse::input {

namespace {

constexpr std::chrono::milliseconds kReopenInterval{1000};

int milliseconds_until(Clock::time_point deadline) {
  const auto left =
      std::chrono::duration_cast<std::chrono::milliseconds>(deadline - Clock::now()).count();
  return left < 0 ? 0 : static_cast<int>(left);
}

// Everything the port's thread owns.
class PortWorker {
 public:
  PortWorker(const std::string& port, const SerialOptions& options)
      : name_(port), session_(port, options.compressed) {}

  // One round: open the port if due, let the session act, and return how long to sleep.
  int step(std::vector<InputEvent>& events) {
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

  // The port's descriptor polled readable, or hung up.
  void service(short revents, std::vector<InputEvent>& events) {
    received_.clear();
    const bool read = port_.read_available(received_);
    session_.receive(received_, Clock::now(), events);
    if (!read) {
      lose(port_.last_error(), events);
    } else if (revents & (POLLHUP | POLLERR | POLLNVAL)) {
      lose("the port hung up (device unplugged?)", events);
    }
  }

  int descriptor() const { return port_.descriptor(); }
  const std::string& device() const { return session_.device(); }

 private:
  void open(Clock::time_point now, std::vector<InputEvent>& events) {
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

  void lose(const std::string& reason, std::vector<InputEvent>& events) {
    const Clock::time_point now = Clock::now();
    session_.port_lost(reason, now, events);
    port_.close();
    open_error_.clear();
    next_open_ = now + kReopenInterval;
  }

  const std::string name_;
  SerialPort port_;
  SerialSession session_;
  std::vector<PortAction> actions_;
  std::string received_;
  std::string open_error_;
  Clock::time_point next_open_{};
};

}  // namespace

SerialSource::SerialSource(std::string port, SerialOptions options)
    : port_(std::move(port)), options_(options) {
  wake_fd_ = eventfd(0, EFD_CLOEXEC | EFD_NONBLOCK);
  if (wake_fd_ < 0) throw std::system_error(errno, std::generic_category(), "eventfd");
  thread_ = std::thread([this] { run(); });
}

SerialSource::~SerialSource() {
  const std::uint64_t one = 1;
  [[maybe_unused]] const ssize_t written = ::write(wake_fd_, &one, sizeof one);
  thread_.join();
  ::close(wake_fd_);
}

std::string SerialSource::describe() const {
  std::lock_guard lock(mutex_);
  return device_.empty() ? "serial port " + port_ : device_;
}

void SerialSource::run() {
  PortWorker worker(port_, options_);
  std::vector<InputEvent> events;
  for (;;) {
    const int sleep_ms = worker.step(events);
    publish(events, worker.device());

    pollfd fds[2] = {{wake_fd_, POLLIN, 0}, {worker.descriptor(), POLLIN, 0}};
    if (::poll(fds, 2, sleep_ms) < 0 && errno != EINTR) return;
    if (fds[0].revents != 0) return;
    if (fds[1].fd >= 0 && fds[1].revents != 0) {
      worker.service(fds[1].revents, events);
      publish(events, worker.device());
    }
  }
}

void SerialSource::publish(std::vector<InputEvent>& events, const std::string& device) {
  std::lock_guard lock(mutex_);
  device_ = device;
  if (events.empty()) return;
  queue_.insert(queue_.end(), std::make_move_iterator(events.begin()),
                std::make_move_iterator(events.end()));
  events.clear();
  ready_.notify_all();
}

bool SerialSource::poll(std::vector<InputEvent>& out) {
  std::lock_guard lock(mutex_);
  out.insert(out.end(), std::make_move_iterator(queue_.begin()),
             std::make_move_iterator(queue_.end()));
  queue_.clear();
  return true;
}

bool SerialSource::wait(std::vector<InputEvent>& out, std::chrono::milliseconds timeout) {
  std::unique_lock lock(mutex_);
  ready_.wait_for(lock, timeout, [this] { return !queue_.empty(); });
  out.insert(out.end(), std::make_move_iterator(queue_.begin()),
             std::make_move_iterator(queue_.end()));
  queue_.clear();
  return true;
}

}  // namespace ballmouse::input
