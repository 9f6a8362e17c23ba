#include "emulated_port.h"

#include <sstream>
#include <stdexcept>

namespace ballmouse::emulator {

EmulatedPort::EmulatedPort(const std::string& model, const std::string& script,
                           const std::filesystem::path& link)
    : device_(make_device(model)) {
  if (!device_) throw std::invalid_argument("unknown emulated model " + model);
  std::istringstream text(script);
  player_ = std::make_unique<Player>(*device_, parse_script(text, device_->family()));
  pty_.link_at(link);
  options_.should_stop = [this] { return stop_.load(); };
  thread_ = std::thread([this] { run_on_pty(*device_, *player_, pty_, options_); });
}

EmulatedPort::~EmulatedPort() {
  stop_ = true;
  thread_.join();
}

}  // namespace ballmouse::emulator
