// linux_usb_bridge_server: the simulated bridge (the real firmware ELF in simavr, an emulated
// serial device on USART1) offered over USB/IP on 127.0.0.1, for a QEMU guest's vhci-hcd
// (docs/testing.md §6). Simulated time follows the wall clock; a control transfer, done at once
// in simulated time, may put it a few milliseconds ahead.
//
// A second port takes one-line commands from the guest's tests, answered "ok" or "error ...":
//   play NAME   start the script NAME (--script NAME=FILE) on the emulated device now
//   mark NAME   start a new recording segment NAME
// Each of them starts a segment; on SIGTERM the server writes, per segment, the bytes the
// device sent (NAME.device.bin) and the bytes the bridge sent it (NAME.bridge.bin).
//
// Prints "usbip PORT control PORT" on stdout once both ports listen; logs on stderr.
#include <arpa/inet.h>
#include <netinet/in.h>
#include <netinet/tcp.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "host/emulator/device.h"
#include "host/emulator/script.h"
#include "imported_bridge.h"
#include "tests/firmware/harness/simulated_bridge.h"

namespace ballmouse::usbip {

namespace {

using sim::Cycles;

// The longest stretch simulated between two looks at the sockets.
constexpr Cycles kSlice = sim::milliseconds(2);
constexpr int kIdlePollMs = 1;

volatile std::sig_atomic_t stop_requested = 0;

void request_stop(int) {
  stop_requested = 1;
}

void log_line(const std::string& line) {
  std::fprintf(stderr, "[bridge-server] %s\n", line.c_str());
}

int listen_on(std::uint16_t port, std::uint16_t* bound) {
  const int fd = socket(AF_INET, SOCK_STREAM | SOCK_NONBLOCK | SOCK_CLOEXEC, 0);
  if (fd < 0) throw std::runtime_error(std::string("socket: ") + std::strerror(errno));
  const int one = 1;
  setsockopt(fd, SOL_SOCKET, SO_REUSEADDR, &one, sizeof one);
  sockaddr_in address{};
  address.sin_family = AF_INET;
  address.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  address.sin_port = htons(port);
  socklen_t length = sizeof address;
  if (bind(fd, reinterpret_cast<sockaddr*>(&address), sizeof address) != 0 || listen(fd, 4) != 0 ||
      getsockname(fd, reinterpret_cast<sockaddr*>(&address), &length) != 0) {
    throw std::runtime_error("cannot listen on 127.0.0.1:" + std::to_string(port) + ": " +
                             std::strerror(errno));
  }
  *bound = ntohs(address.sin_port);
  return fd;
}

struct Segment {
  std::string name;
  std::size_t device_start;
  std::size_t bridge_start;
};

class Server {
 public:
  Server(const std::string& model, std::map<std::string, std::vector<emulator::ScriptStep>> scripts,
         std::filesystem::path record_dir)
      : scripts_(std::move(scripts)),
        record_dir_(std::move(record_dir)),
        imported_(
            bridge_, [this](const std::vector<std::uint8_t>& bytes) { queue(bytes); }, log_line) {
    bridge_.connect_device(model);
    segments_.push_back({"start", 0, 0});
  }

  void run(std::uint16_t usbip_port, std::uint16_t control_port);
  void write_recordings();

 private:
  void accept_usbip();
  void read_usbip();
  bool handle_operation();
  void accept_control();
  std::string command(const std::string& line);
  void close_client(const std::string& why);
  void queue(const std::vector<std::uint8_t>& bytes) {
    output_.insert(output_.end(), bytes.begin(), bytes.end());
  }
  void flush();
  bool keep_pace();

  sim::SimulatedBridge bridge_;
  std::map<std::string, std::vector<emulator::ScriptStep>> scripts_;
  std::filesystem::path record_dir_;
  ImportedBridge imported_;
  std::vector<Segment> segments_;
  int usbip_listener_ = -1;
  int control_listener_ = -1;
  int client_ = -1;
  std::vector<std::uint8_t> input_;
  std::vector<std::uint8_t> output_;
  std::chrono::steady_clock::time_point wall_start_;
  Cycles cycle_start_ = 0;
};

void Server::run(std::uint16_t usbip_port, std::uint16_t control_port) {
  std::uint16_t bound_usbip = 0;
  std::uint16_t bound_control = 0;
  usbip_listener_ = listen_on(usbip_port, &bound_usbip);
  control_listener_ = listen_on(control_port, &bound_control);
  std::printf("usbip %u control %u\n", bound_usbip, bound_control);
  std::fflush(stdout);

  wall_start_ = std::chrono::steady_clock::now();
  cycle_start_ = bridge_.board().now();
  bool caught_up = true;
  while (!stop_requested) {
    std::vector<pollfd> fds = {{usbip_listener_, POLLIN, 0}, {control_listener_, POLLIN, 0}};
    if (client_ >= 0) fds.push_back({client_, POLLIN, 0});
    if (poll(fds.data(), fds.size(), caught_up ? kIdlePollMs : 0) < 0 && errno != EINTR) {
      throw std::runtime_error(std::string("poll: ") + std::strerror(errno));
    }
    // The client first: a replug's new connection may be waiting behind the old one's end.
    if (fds.size() > 2 && fds[2].revents) read_usbip();
    if (fds[0].revents & POLLIN) accept_usbip();
    if (fds[1].revents & POLLIN) accept_control();
    caught_up = keep_pace();
    if (client_ >= 0 && imported_.detached_since_import()) {
      close_client("the bridge detached (new USB identity)");
    }
    flush();
    if (bridge_.board().stopped()) {
      throw std::runtime_error("the firmware stopped: " + bridge_.board().stop_reason());
    }
  }
}

// Simulates one slice towards the wall clock's time; true once simulated time has caught up.
bool Server::keep_pace() {
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start_).count();
  const Cycles target = cycle_start_ + static_cast<Cycles>(seconds * sim::kCpuFrequency);
  sim::Board& board = bridge_.board();
  if (board.now() < target) board.run_until(std::min(target, board.now() + kSlice));
  return board.now() >= target;
}

void Server::accept_usbip() {
  const int fd = accept4(usbip_listener_, nullptr, nullptr, SOCK_NONBLOCK | SOCK_CLOEXEC);
  if (fd < 0) return;
  if (client_ >= 0) {
    log_line("a second client while one is connected: refused");
    close(fd);
    return;
  }
  const int one = 1;
  setsockopt(fd, IPPROTO_TCP, TCP_NODELAY, &one, sizeof one);
  client_ = fd;
  input_.clear();
  output_.clear();
}

void Server::read_usbip() {
  std::uint8_t chunk[4096];
  const ssize_t got = recv(client_, chunk, sizeof chunk, 0);
  if (got == 0 || (got < 0 && errno != EAGAIN && errno != EINTR)) {
    close_client(got == 0 ? "the client closed the connection" : std::strerror(errno));
    return;
  }
  if (got < 0) return;
  input_.insert(input_.end(), chunk, chunk + got);
  if (!imported_.imported()) {
    if (!handle_operation()) close_client("operation done");
    return;
  }
  if (!imported_.receive(input_)) close_client("protocol error");
}

// Before the import: OP_REQ_IMPORT, anything else refused. False when the connection is done.
bool Server::handle_operation() {
  if (input_.size() < kOpHeaderSize) return true;
  const OpHeader header = parse_op_header(input_.data());
  if (header.code == kOpRequestImport && input_.size() < kOpHeaderSize + kBusIdSize) return true;
  std::string problem;
  if (header.code == kOpRequestImport) {
    const std::string bus_id(
        reinterpret_cast<const char*>(input_.data() + kOpHeaderSize),
        strnlen(reinterpret_cast<const char*>(input_.data() + kOpHeaderSize), kBusIdSize));
    input_.erase(input_.begin(), input_.begin() + kOpHeaderSize + kBusIdSize);
    const std::optional<DeviceRecord> record =
        bus_id == "1-1" ? imported_.import(bus_id, problem) : std::nullopt;
    if (!record) {
      log_line("import of \"" + bus_id +
               "\" refused: " + (problem.empty() ? "no such bus ID" : problem));
      queue(op_header(kOpReplyImport, 1));
      return false;
    }
    std::vector<std::uint8_t> reply = op_header(kOpReplyImport, 0);
    append_device_record(reply, *record);
    queue(reply);
    return true;
  }
  char what[48];
  std::snprintf(what, sizeof what, "operation 0x%04x not offered", header.code);
  log_line(what);
  queue(op_header(static_cast<std::uint16_t>(header.code & 0x7FFF), 1));
  return false;
}

void Server::close_client(const std::string& why) {
  flush();
  log_line("client gone: " + why);
  imported_.release();
  close(client_);
  client_ = -1;
  input_.clear();
  output_.clear();
}

void Server::flush() {
  std::size_t sent = 0;
  while (client_ >= 0 && sent < output_.size()) {
    const ssize_t n = send(client_, output_.data() + sent, output_.size() - sent, MSG_NOSIGNAL);
    if (n > 0) {
      sent += static_cast<std::size_t>(n);
    } else if (n < 0 && errno != EAGAIN && errno != EINTR) {
      break;
    } else {
      pollfd out{client_, POLLOUT, 0};
      poll(&out, 1, 10);
    }
  }
  output_.clear();
}

// The guest's commands are one short line each, sent at once: read with a short timeout.
void Server::accept_control() {
  const int fd = accept4(control_listener_, nullptr, nullptr, SOCK_CLOEXEC);
  if (fd < 0) return;
  timeval timeout{1, 0};
  setsockopt(fd, SOL_SOCKET, SO_RCVTIMEO, &timeout, sizeof timeout);
  std::string line;
  char c = 0;
  while (line.size() < 200 && recv(fd, &c, 1, 0) == 1 && c != '\n')
    line += c;
  const std::string reply = command(line) + "\n";
  send(fd, reply.data(), reply.size(), MSG_NOSIGNAL);
  close(fd);
}

std::string Server::command(const std::string& line) {
  const std::size_t space = line.find(' ');
  const std::string verb = line.substr(0, space);
  const std::string name = space == std::string::npos ? "" : line.substr(space + 1);
  if ((verb != "play" && verb != "mark") || name.empty() ||
      name.find_first_of("/. ") != std::string::npos) {
    return "error: expected \"play NAME\" or \"mark NAME\", got \"" + line + "\"";
  }
  if (verb == "play" && !scripts_.contains(name)) return "error: no script \"" + name + "\"";
  segments_.push_back(
      {name, bridge_.serial().device_output().size(), bridge_.serial().sent_by_bridge().size()});
  if (verb == "play") bridge_.serial().play(scripts_.at(name));
  log_line(line + " at " + std::to_string(bridge_.board().now() / sim::kCyclesPerMillisecond) +
           " ms");
  return "ok " + name;
}

void Server::write_recordings() {
  if (record_dir_.empty()) return;
  std::filesystem::create_directories(record_dir_);
  const std::string& device = bridge_.serial().device_output();
  const auto& bridge = bridge_.serial().sent_by_bridge();
  for (std::size_t i = 0; i < segments_.size(); ++i) {
    const Segment& segment = segments_[i];
    const bool last = i + 1 == segments_.size();
    const std::size_t device_end = last ? device.size() : segments_[i + 1].device_start;
    const std::size_t bridge_end = last ? bridge.size() : segments_[i + 1].bridge_start;
    std::ofstream(record_dir_ / (segment.name + ".device.bin"), std::ios::binary)
        << device.substr(segment.device_start, device_end - segment.device_start);
    std::ofstream sent(record_dir_ / (segment.name + ".bridge.bin"), std::ios::binary);
    for (std::size_t b = segment.bridge_start; b < bridge_end; ++b)
      sent.put(static_cast<char>(bridge[b].byte));
  }
}

std::map<std::string, std::vector<emulator::ScriptStep>> load_scripts(
    const std::vector<std::string>& arguments, Family family) {
  std::map<std::string, std::vector<emulator::ScriptStep>> scripts;
  for (const std::string& argument : arguments) {
    const std::size_t equals = argument.find('=');
    if (equals == std::string::npos || equals == 0) {
      throw std::invalid_argument("--script wants NAME=FILE, got \"" + argument + "\"");
    }
    const std::string path = argument.substr(equals + 1);
    std::ifstream file(path);
    if (!file) throw std::invalid_argument("cannot read script " + path);
    try {
      scripts[argument.substr(0, equals)] = emulator::parse_script(file, family);
    } catch (const emulator::ScriptError& error) {
      throw std::invalid_argument(path + ": " + error.what());
    }
  }
  return scripts;
}

}  // namespace

}  // namespace ballmouse::usbip

int main(int argc, char** argv) {
  using namespace ballmouse;
  CLI::App app{"The simulated bridge over USB/IP, for a QEMU guest's vhci-hcd"};
  std::string model = "4000flx";
  std::vector<std::string> script_arguments;
  std::string record_dir;
  std::uint16_t usbip_port = 0;
  std::uint16_t control_port = 0;
  app.add_option("--model", model, "Emulated serial device (host/emulator short name)");
  app.add_option("--script", script_arguments, "NAME=FILE: a JSON-lines script to play on demand");
  app.add_option("--record-dir", record_dir, "Where the per-segment byte recordings go on exit");
  app.add_option("--port", usbip_port, "USB/IP port on 127.0.0.1 (0: any free one)");
  app.add_option("--control-port", control_port, "Command port on 127.0.0.1 (0: any free one)");
  CLI11_PARSE(app, argc, argv);

  std::signal(SIGTERM, usbip::request_stop);
  std::signal(SIGINT, usbip::request_stop);
  try {
    const auto device = emulator::make_device(model);
    if (!device) throw std::invalid_argument("no emulated device \"" + model + "\"");
    usbip::Server server(model, usbip::load_scripts(script_arguments, device->family()),
                         record_dir);
    try {
      server.run(usbip_port, control_port);
    } catch (const std::runtime_error& error) {
      server.write_recordings();
      throw;
    }
    server.write_recordings();
  } catch (const std::exception& error) {
    std::fprintf(stderr, "linux_usb_bridge_server: %s\n", error.what());
    return 1;
  }
  return 0;
}
