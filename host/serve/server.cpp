#include "host/serve/server.h"

#include <poll.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <iostream>
#include <vector>

#include "host/input/serial_worker.h"
#include "host/serve/settings_file.h"
#include "host/serve/uhid_device.h"
#include "host/serve/virtual_bridge.h"
#include "protocol/hid_descriptor.h"

namespace ballmouse::serve {
namespace {

constexpr const char* kName = "ballmouse serve: ";
// The bridge's bcdDevice (firmware/usb/usb_descriptors.cpp): 0.1.0, the project's version.
constexpr std::uint32_t kDeviceVersion = 0x0010;
constexpr std::uint16_t kBusUsb = 0x03;  // BUS_USB: hidapi lists hidraw devices of USB and a few
constexpr int kLongestSleepMs = 1000;

std::uint32_t milliseconds_now() {
  return static_cast<std::uint32_t>(
      std::chrono::duration_cast<std::chrono::milliseconds>(input::Clock::now().time_since_epoch())
          .count());
}

UhidIdentity identity_of(const VirtualBridge& bridge, const std::string& port) {
  const PersonalityProfile& profile = bridge.profile();
  const PersonalityIdentity& usb = personality_identity(profile, bridge.settings().pro_usb_id);
  const std::string name = std::filesystem::path(port).filename().string();
  UhidIdentity identity;
  identity.name = std::string(profile.manufacturer) + " " + usb.product;
  identity.phys = "ballmouse-serve/" + name;
  // The bridges' serial numbers start with "ballmouse" (docs/hid-devices.md §2.8).
  identity.uniq = "ballmouse-serve-" + name;
  identity.bus = kBusUsb;
  identity.vendor = usb.usb_id.vendor;
  identity.product = usb.usb_id.product;
  identity.version = kDeviceVersion;
  identity.report_descriptor = {profile.report_descriptor, profile.report_descriptor_length};
  return identity;
}

bool same_identity(const BridgeSettings& a, const BridgeSettings& b) {
  const UsbId first = bridge_usb_id(a);
  const UsbId second = bridge_usb_id(b);
  return a.personality == b.personality && first.vendor == second.vendor &&
         first.product == second.product;
}

class Server {
 public:
  Server(const ServeOptions& options, const BridgeSettings& settings,
         std::optional<UhidDevice> uhid)
      : options_(options),
        uhid_(std::move(uhid)),
        bridge_(settings, milliseconds_now()),
        worker_(options.port, false) {}

  int run(const std::function<bool()>& stop) {
    std::vector<input::InputEvent> events;
    int sleep_ms = worker_.step(events);
    // A port that is wrong from the start is the user's mistake, not an adapter unplugged.
    if (!worker_.open_error().empty()) {
      std::cerr << kName << "cannot open " << options_.port << ": " << worker_.open_error() << '\n';
      return 1;
    }
    std::string error;
    if (!uhid_) uhid_ = UhidDevice::open(options_.uhid_path, error);
    if (!uhid_) {
      std::cerr << kName << error << '\n';
      return 1;
    }
    if (!create()) return 1;
    for (; !stop(); sleep_ms = worker_.step(events)) {
      sleep_ms = std::min(sleep_ms, kLongestSleepMs);
      handle(events);
      if (!send_due_reports()) return 1;
      if (const std::optional<std::uint32_t> next = bridge_.next_report_in_ms(milliseconds_now()))
        sleep_ms = std::min(sleep_ms, static_cast<int>(*next));

      pollfd fds[2] = {{uhid_->descriptor(), POLLIN, 0}, {worker_.descriptor(), POLLIN, 0}};
      if (::poll(fds, 2, sleep_ms) < 0) {
        if (errno == EINTR) continue;
        std::cerr << kName << "poll: " << std::strerror(errno) << '\n';
        return 1;
      }
      if (fds[1].fd >= 0 && fds[1].revents != 0) {
        worker_.service(fds[1].revents, events);
        handle(events);
        if (!send_due_reports()) return 1;
      }
      if (fds[0].revents & POLLIN) {
        if (!answer_request() || (recreate_due_ && !recreate())) return 1;
      } else if (fds[0].revents != 0) {
        std::cerr << kName << options_.uhid_path << " failed\n";
        return 1;
      }
    }
    uhid_->destroy();
    return 0;
  }

 private:
  bool create() {
    if (uhid_->create(identity_of(bridge_, options_.port))) {
      std::cerr << kName << "serving " << options_.port << " as "
                << identity_of(bridge_, options_.port).name << " through " << options_.uhid_path
                << '\n';
      return true;
    }
    std::cerr << kName << "cannot create the device on " << options_.uhid_path << ": "
              << uhid_->error() << '\n';
    return false;
  }

  // After a change of USB identity, once the request is answered: the device goes and comes back
  // with the new descriptors, as the bridge re-enumerates (docs/bridge.md §1).
  bool recreate() {
    recreate_due_ = false;
    if (!uhid_->destroy()) {
      std::cerr << kName << "cannot destroy the device: " << uhid_->error() << '\n';
      return false;
    }
    bridge_.on_host_opened(milliseconds_now());
    return create();
  }

  void handle(std::vector<input::InputEvent>& events) {
    for (const input::InputEvent& event : events) {
      switch (event.kind) {
        case input::InputEvent::Kind::motion:
        case input::InputEvent::Kind::buttons:
          bridge_.on_event(event, worker_.session().family(), worker_.session().model());
          break;
        case input::InputEvent::Kind::connected:
          worker_.session().set_host_led(bridge_.host_led());
          std::cerr << kName << event.device << ": " << event.message << '\n';
          break;
        case input::InputEvent::Kind::disconnected:
          bridge_.on_device_lost();
          std::cerr << kName << event.device << " disconnected: " << event.message << '\n';
          break;
        case input::InputEvent::Kind::error:
          std::cerr << kName << event.message << '\n';
          break;
      }
    }
    events.clear();
  }

  bool send_due_reports() {
    for (;;) {
      const std::vector<std::uint8_t> report = bridge_.take_report(milliseconds_now());
      if (report.empty()) return true;
      if (!uhid_->send_input(report)) {
        std::cerr << kName << "cannot write a report to " << options_.uhid_path << ": "
                  << uhid_->error() << '\n';
        return false;
      }
    }
  }

  bool answer_request() {
    const std::optional<UhidRequest> request = uhid_->read_request();
    if (!request) {
      std::cerr << kName << "cannot read " << options_.uhid_path << ": " << uhid_->error() << '\n';
      return false;
    }
    switch (request->kind) {
      case UhidRequest::Kind::open:
        bridge_.on_host_opened(milliseconds_now());
        return true;
      case UhidRequest::Kind::output:
        apply_report(request->report_type, request->data);
        return true;
      case UhidRequest::Kind::get_report:
        return uhid_->reply_get_report(
            request->id, bridge_.get_report(request->report_type, request->report_id));
      case UhidRequest::Kind::set_report:
        return uhid_->reply_set_report(request->id,
                                       apply_report(request->report_type, request->data));
      default:
        return true;
    }
  }

  // An output or feature report from the host; false when refused.
  bool apply_report(UhidReportType type, const std::vector<std::uint8_t>& report) {
    BridgeSettings settings{};
    switch (bridge_.set_report(type, report, settings)) {
      case VirtualBridge::SetReport::refused:
        return false;
      case VirtualBridge::SetReport::accepted:
        worker_.session().set_host_led(bridge_.host_led());
        return true;
      case VirtualBridge::SetReport::new_settings:
        break;
    }
    // Kept before they take effect, as the bridge keeps them in EEPROM: settings that could not
    // be saved are refused, and the file keeps the old ones.
    if (const std::string error = save_settings(options_.settings_path, settings); !error.empty()) {
      std::cerr << kName << "settings not changed: " << error << '\n';
      return false;
    }
    const bool identity_changed = !same_identity(settings, bridge_.settings());
    bridge_.apply_settings(settings);
    recreate_due_ = identity_changed;
    return true;
  }

  const ServeOptions& options_;
  std::optional<UhidDevice> uhid_;  // opened once the port is, unless given
  VirtualBridge bridge_;
  input::SerialWorker worker_;
  bool recreate_due_ = false;
};

}  // namespace

int serve(const ServeOptions& options, const std::function<bool()>& stop) {
  return serve(options, std::nullopt, stop);
}

int serve(const ServeOptions& options, std::optional<UhidDevice> uhid,
          const std::function<bool()>& stop) {
  std::string error;
  std::optional<BridgeSettings> settings = load_settings(options.settings_path, error);
  if (!settings) {
    std::cerr << kName << error << '\n';
    return 1;
  }
  if (options.personality && *options.personality != settings->personality) {
    settings->personality = *options.personality;
    if (const std::string saved = save_settings(options.settings_path, *settings); !saved.empty()) {
      std::cerr << kName << saved << '\n';
      return 1;
    }
  }
  Server server(options, *settings, std::move(uhid));
  return server.run(stop);
}

}  // namespace ballmouse::serve
