#include "serial_source.h"

#include <poll.h>
#include <sys/eventfd.h>
#include <unistd.h>

#include <cerrno>
#include <system_error>

#include "host/input/serial_worker.h"

namespace ballmouse::input {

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
  SerialWorker worker(port_, options_.compressed);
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
