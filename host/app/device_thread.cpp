#include "host/app/device_thread.h"

namespace ballmouse::app {
namespace {

// How long the thread may take to notice that the program quits.
constexpr std::chrono::milliseconds kStopLatency{100};

}  // namespace

DeviceThread::DeviceThread(std::unique_ptr<input::Source> source, std::function<void()> wake)
    : source_(std::move(source)), wake_(std::move(wake)), thread_([this] { read(); }) {}

DeviceThread::~DeviceThread() {
  stopping_ = true;
  thread_.join();
}

void DeviceThread::take(std::vector<input::InputEvent>& events) {
  const std::lock_guard lock(mutex_);
  events.insert(events.end(), std::make_move_iterator(arrived_.begin()),
                std::make_move_iterator(arrived_.end()));
  arrived_.clear();
}

void DeviceThread::read() {
  std::vector<input::InputEvent> batch;
  bool more = true;
  while (more && !stopping_) {
    more = source_->wait(batch, kStopLatency);
    if (batch.empty()) continue;
    {
      const std::lock_guard lock(mutex_);
      arrived_.insert(arrived_.end(), std::make_move_iterator(batch.begin()),
                      std::make_move_iterator(batch.end()));
    }
    batch.clear();
    wake_();
  }
}

}  // namespace ballmouse::app
