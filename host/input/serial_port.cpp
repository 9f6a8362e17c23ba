#include "serial_port.h"

#include <libserialport.h>

#include <cerrno>
#include <filesystem>
#include <system_error>

namespace ballmouse::input {

namespace {

constexpr int kBaudRate = 9600;
constexpr unsigned kWriteTimeoutMs = 100;

std::string os_reason(int code) {
  std::string reason = std::system_category().message(code);
  if (code == EACCES) reason += " (is your user in the dialout group?)";
  if (code == ENOTTY) reason += " (not a serial port)";
  return reason;
}

// host-notes.md 5.2: libserialport accepts only /dev/<x> with a sysfs class/tty/<x> entry. A
// symlink elsewhere (a pseudo-terminal's, or one made by hand) is found when named through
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

}  // namespace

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
  sp_port* port = find_port(name);
  if (port == nullptr) return fail("not a serial port that libserialport recognises");
  if (sp_open(port, SP_MODE_READ_WRITE) != SP_OK) {
    const int code = sp_last_error_code();
    sp_free_port(port);
    return fail(os_reason(code));
  }
  port_ = port;
  return set_line(LineSetting::spaceorb_8n1_powered);
}

void SerialPort::close() {
  if (port_ == nullptr) return;
  sp_close(port_);
  sp_free_port(port_);
  port_ = nullptr;
}

bool SerialPort::set_line(LineSetting line) {
  sp_port_config* config = nullptr;
  if (sp_new_config(&config) != SP_OK) return fail("out of memory");
  sp_set_config_baudrate(config, kBaudRate);
  sp_set_config_bits(config, 8);
  sp_set_config_parity(config, SP_PARITY_NONE);
  switch (line) {
    case LineSetting::spaceball_8n1_xonxoff:  // 1.1
      sp_set_config_stopbits(config, 1);
      sp_set_config_flowcontrol(config, SP_FLOWCONTROL_XONXOFF);
      sp_set_config_rts(config, SP_RTS_ON);
      break;
    case LineSetting::magellan_8n2_rtscts:  // 2.1
      sp_set_config_stopbits(config, 2);
      sp_set_config_flowcontrol(config, SP_FLOWCONTROL_RTSCTS);
      break;
    case LineSetting::spaceorb_8n1_powered:  // 3.1: DTR and RTS power the SpaceOrb
      sp_set_config_stopbits(config, 1);
      sp_set_config_flowcontrol(config, SP_FLOWCONTROL_NONE);
      sp_set_config_rts(config, SP_RTS_ON);
      break;
  }
  sp_set_config_dtr(config, SP_DTR_ON);
  const sp_return result = sp_set_config(port_, config);
  const int code = sp_last_error_code();
  sp_free_config(config);
  if (result != SP_OK) return fail("cannot set the line: " + os_reason(code));
  return true;
}

bool SerialPort::write(std::string_view bytes) {
  if (bytes.empty()) return true;
  // libserialport returns byte counts through its sp_return type; they are no enumerators, so
  // they are taken as the int they are.
  const int written = sp_blocking_write(port_, bytes.data(), bytes.size(), kWriteTimeoutMs);
  if (written < 0) return fail(os_reason(sp_last_error_code()));
  if (static_cast<std::size_t>(written) < bytes.size()) {
    return fail("write timed out (is the device holding off flow control?)");
  }
  return true;
}

bool SerialPort::read_available(std::string& out) {
  char buffer[256];
  for (;;) {
    const int count = sp_nonblocking_read(port_, buffer, sizeof buffer);
    if (count < 0) return fail(os_reason(sp_last_error_code()));
    if (count == 0) return true;
    out.append(buffer, static_cast<std::size_t>(count));
  }
}

int SerialPort::descriptor() const {
  int fd = -1;
  if (port_ == nullptr || sp_get_port_handle(port_, &fd) != SP_OK) return -1;
  return fd;
}

}  // namespace ballmouse::input
