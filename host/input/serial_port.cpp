#include "serial_port.h"

#include <libserialport.h>

#include <cerrno>
#include <cstddef>
#include <filesystem>
#include <system_error>

#include "host/input/serial_backend.h"

namespace ballmouse::input {

namespace serial {

namespace {

constexpr LineParameters kLines[] = {
    {LineSetting::spaceball_8n1_xonxoff, 1, FlowControl::xon_xoff, true, true},  // 1.1
    {LineSetting::magellan_8n2_rtscts, 2, FlowControl::rts_cts, false, true},    // 2.1
    // 3.1: DTR and RTS power the SpaceOrb
    {LineSetting::spaceorb_8n1_powered, 1, FlowControl::none, true, true},
};

constexpr bool lines_in_order() {
  for (std::size_t i = 0; i < std::size(kLines); ++i) {
    if (static_cast<std::size_t>(kLines[i].line) != i) return false;
  }
  return true;
}
static_assert(lines_in_order(), "kLines is indexed by LineSetting");

}  // namespace

const LineParameters& line_parameters(LineSetting line) {
  return kLines[static_cast<std::size_t>(line)];
}

}  // namespace serial

namespace {

using serial::Backend;
using serial::FlowControl;
using serial::LineParameters;

std::string os_reason(int code) {
  std::string reason = std::system_category().message(code);
  if (code == EACCES) reason += " (is your user in the dialout group?)";
  if (code == ENOTTY) reason += " (not a serial port)";
  return reason;
}

// docs/architecture.md §5.2: libserialport accepts only /dev/<x> with a sysfs class/tty/<x> entry.
// A symlink elsewhere (a pseudo-terminal's, or one made by hand) is found when named through
// "/dev/../../.." and its absolute path: open() normalises that to the symlink, and the sysfs
// lookup walks back up to / and reads the symlink.
sp_port* find_port(const std::string& name) {
  sp_port* port = nullptr;
  if (sp_get_port_by_name(name.c_str(), &port) == SP_OK) return port;
  std::error_code error;
  if (!std::filesystem::is_symlink(name, error)) return nullptr;
  const std::string alias = "/dev/../../.." + std::filesystem::absolute(name, error).string();
  if (error || sp_get_port_by_name(alias.c_str(), &port) != SP_OK) return nullptr;
  return port;
}

class LibserialportBackend final : public Backend {
 public:
  explicit LibserialportBackend(sp_port* port) : port_(port) {}
  ~LibserialportBackend() override {
    sp_close(port_);
    sp_free_port(port_);
  }
  LibserialportBackend(const LibserialportBackend&) = delete;
  LibserialportBackend& operator=(const LibserialportBackend&) = delete;

  // Takes `port` over, open or not; nullptr with the errno in `code` when sp_open() fails.
  static std::unique_ptr<Backend> open(sp_port* port, int& code) {
    if (sp_open(port, SP_MODE_READ_WRITE) != SP_OK) {
      code = sp_last_error_code();
      sp_free_port(port);
      return nullptr;
    }
    return std::make_unique<LibserialportBackend>(port);
  }

  std::string_view name() const override { return "libserialport"; }

  int set_line(const LineParameters& line) override {
    sp_port_config* config = nullptr;
    if (sp_new_config(&config) != SP_OK) return ENOMEM;
    sp_set_config_baudrate(config, serial::kBaudRate);
    sp_set_config_bits(config, 8);
    sp_set_config_parity(config, SP_PARITY_NONE);
    sp_set_config_stopbits(config, line.stop_bits);
    sp_set_config_flowcontrol(config, line.flow == FlowControl::xon_xoff  ? SP_FLOWCONTROL_XONXOFF
                                      : line.flow == FlowControl::rts_cts ? SP_FLOWCONTROL_RTSCTS
                                                                          : SP_FLOWCONTROL_NONE);
    if (line.rts) sp_set_config_rts(config, SP_RTS_ON);
    if (line.dtr) sp_set_config_dtr(config, SP_DTR_ON);
    const sp_return result = sp_set_config(port_, config);
    const int code = sp_last_error_code();
    sp_free_config(config);
    return result == SP_OK ? 0 : code;
  }

  int write(std::string_view bytes) override {
    // libserialport returns byte counts through its sp_return type; they are no enumerators, so
    // they are taken as the int they are.
    const int written = sp_blocking_write(port_, bytes.data(), bytes.size(),
                                          static_cast<unsigned>(serial::kWriteTimeout.count()));
    if (written < 0) return sp_last_error_code();
    return static_cast<std::size_t>(written) < bytes.size() ? ETIMEDOUT : 0;
  }

  int read_available(std::string& out) override {
    char buffer[256];
    for (std::size_t taken = 0; taken < serial::kReadRound;) {
      const int count = sp_nonblocking_read(port_, buffer, sizeof buffer);
      if (count < 0) return sp_last_error_code();
      if (count == 0) return 0;
      out.append(buffer, static_cast<std::size_t>(count));
      taken += static_cast<std::size_t>(count);
    }
    return 0;
  }

  int descriptor() const override {
    int fd = -1;
    return sp_get_port_handle(port_, &fd) == SP_OK ? fd : -1;
  }

 private:
  sp_port* port_;
};

}  // namespace

SerialPort::SerialPort() = default;

SerialPort::~SerialPort() {
  close();
}

bool SerialPort::fail(std::string what) {
  error_ = std::move(what);
  return false;
}

bool SerialPort::open(const std::string& name) {
  close();
  std::error_code error;
  if (!std::filesystem::exists(name, error)) return fail(os_reason(ENOENT));
  int code = 0;
  if (sp_port* port = find_port(name)) {
    backend_ = LibserialportBackend::open(port, code);
    // A modem-line ioctl that answers ENOTTY (docs/architecture.md §5.3) leaves the port to
    // termios.
    if (backend_ == nullptr && code != ENOTTY) return fail(os_reason(code));
  }
  if (backend_ == nullptr) backend_ = serial::open_termios(name, code);
  if (backend_ == nullptr) return fail(code == ENOTTY ? "not a serial port" : os_reason(code));
  return set_line(LineSetting::spaceorb_8n1_powered);
}

void SerialPort::close() {
  backend_.reset();
}

std::string_view SerialPort::backend_name() const {
  return backend_ == nullptr ? std::string_view() : backend_->name();
}

bool SerialPort::set_line(LineSetting line) {
  const int code = backend_->set_line(serial::line_parameters(line));
  return code == 0 || fail("cannot set the line: " + os_reason(code));
}

bool SerialPort::write(std::string_view bytes) {
  if (bytes.empty()) return true;
  const int code = backend_->write(bytes);
  if (code == ETIMEDOUT) return fail("write timed out (is the device holding off flow control?)");
  return code == 0 || fail(os_reason(code));
}

bool SerialPort::read_available(std::string& out) {
  const int code = backend_->read_available(out);
  return code == 0 || fail(os_reason(code));
}

int SerialPort::descriptor() const {
  return backend_ == nullptr ? -1 : backend_->descriptor();
}

}  // namespace ballmouse::input
