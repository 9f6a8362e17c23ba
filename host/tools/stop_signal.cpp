#include "stop_signal.h"

#include <atomic>
#include <csignal>

namespace ballmouse {

namespace {

std::atomic<bool> stopping{false};

void request_stop(int) {
  stopping = true;
}

}  // namespace

void install_stop_handlers() {
  struct sigaction action {};
  action.sa_handler = request_stop;
  sigemptyset(&action.sa_mask);
  sigaction(SIGINT, &action, nullptr);
  sigaction(SIGTERM, &action, nullptr);
  sigaction(SIGHUP, &action, nullptr);
}

bool stop_requested() {
  return stopping;
}

}  // namespace ballmouse
