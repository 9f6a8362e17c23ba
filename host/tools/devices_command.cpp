// `ballmouse devices [--json]`: what the host can use as input. HID 6-DOF devices (VID:PID,
// name, path, layout and where it came from, whether this user may open them), serial ports,
// and whether spacenavd answers on its socket.
#include <libserialport.h>
#include <sys/socket.h>
#include <sys/un.h>
#include <unistd.h>

#include <cstdio>
#include <cstring>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include "commands.h"
#include "host/input/hid_device_survey.h"
#include "host/input/hid_enumeration.h"
#include "host/input/hid_hidapi_backend.h"
#include "version.h"

namespace ballmouse {

namespace {

// libspnav 1.0 connects to this path only (docs/architecture.md §5.5).
constexpr const char* kSpacenavdSocket = "/var/run/spnav.sock";

struct SerialPortInfo {
  std::string name;
  std::string description;
  std::string usb_id;  // "0403:6001" for a USB adapter, empty otherwise
};

std::vector<SerialPortInfo> list_serial_ports() {
  std::vector<SerialPortInfo> ports;
  sp_port** list = nullptr;
  if (sp_list_ports(&list) != SP_OK) return ports;
  for (sp_port** port = list; *port != nullptr; ++port) {
    SerialPortInfo info;
    info.name = sp_get_port_name(*port);
    const char* description = sp_get_port_description(*port);
    info.description = description != nullptr ? description : "";
    int vendor_id = 0;
    int product_id = 0;
    if (sp_get_port_transport(*port) == SP_TRANSPORT_USB &&
        sp_get_port_usb_vid_pid(*port, &vendor_id, &product_id) == SP_OK) {
      info.usb_id = input::vendor_product_text(static_cast<std::uint16_t>(vendor_id),
                                               static_cast<std::uint16_t>(product_id));
    }
    ports.push_back(std::move(info));
  }
  sp_free_port_list(list);
  return ports;
}

bool spacenavd_answers() {
  const int fd = ::socket(AF_UNIX, SOCK_STREAM | SOCK_CLOEXEC, 0);
  if (fd < 0) return false;
  sockaddr_un address{};
  address.sun_family = AF_UNIX;
  std::strncpy(address.sun_path, kSpacenavdSocket, sizeof address.sun_path - 1);
  const bool connected =
      ::connect(fd, reinterpret_cast<const sockaddr*>(&address), sizeof address) == 0;
  ::close(fd);
  return connected;
}

std::string hex4(std::uint16_t value) {
  char text[8];
  std::snprintf(text, sizeof text, "%04x", value);
  return text;
}

std::string layout_shape(const input::HidLayout& layout) {
  if (layout.origin == input::HidLayoutOrigin::guess) return "undecided";
  return layout.is_split() ? "split" : "combined";
}

std::string access_text(const input::HidSurveyEntry& device) {
  return device.access == input::HidOpenError::none ? "ok" : device.access_problem;
}

void print_json(const std::vector<input::HidSurveyEntry>& hid,
                const std::vector<SerialPortInfo>& serial, bool spacenavd) {
  nlohmann::ordered_json out;
  out["version"] = project_version();
  out["git"] = git_description()[0] ? nlohmann::ordered_json(git_description()) : nullptr;
  out["hid"] = nlohmann::ordered_json::array();
  for (const input::HidSurveyEntry& device : hid) {
    nlohmann::ordered_json item;
    item["vid"] = hex4(device.entry.vendor_id);
    item["pid"] = hex4(device.entry.product_id);
    item["name"] = input::device_name(device.entry);
    item["path"] = device.entry.path;
    item["serial"] = device.entry.serial_number;
    item["bridge"] = input::is_ballmouse_bridge(device.entry);
    item["layout"] = layout_shape(device.layout);
    item["layout_from"] = input::layout_origin_name(device.layout.origin);
    if (!device.descriptor_problem.empty()) item["descriptor_problem"] = device.descriptor_problem;
    item["access"] = access_text(device);
    out["hid"].push_back(std::move(item));
  }
  out["serial"] = nlohmann::ordered_json::array();
  for (const SerialPortInfo& port : serial) {
    nlohmann::ordered_json item;
    item["port"] = port.name;
    item["description"] = port.description;
    item["usb"] =
        port.usb_id.empty() ? nlohmann::ordered_json() : nlohmann::ordered_json(port.usb_id);
    out["serial"].push_back(std::move(item));
  }
  out["spacenavd"] = {{"socket", kSpacenavdSocket}, {"answers", spacenavd}};
  std::cout << out.dump(2, ' ', true, nlohmann::json::error_handler_t::replace) << '\n';
}

void print_text(const std::vector<input::HidSurveyEntry>& hid,
                const std::vector<SerialPortInfo>& serial, bool spacenavd) {
  std::cout << "HID 6-DOF devices\n";
  if (hid.empty()) std::cout << "  none found\n";
  for (const input::HidSurveyEntry& device : hid) {
    const input::HidDeviceEntry& entry = device.entry;
    std::cout << "  " << input::vendor_product_text(entry.vendor_id, entry.product_id) << "  "
              << input::device_name(entry) << "  " << entry.path << '\n';
    std::cout << "    ";
    if (device.layout.origin == input::HidLayoutOrigin::guess) {
      std::cout << "no descriptor: split or combined decided by the first reports";
    } else {
      std::cout << layout_shape(device.layout) << " layout from the "
                << input::layout_origin_name(device.layout.origin);
    }
    if (input::is_ballmouse_bridge(entry)) {
      std::cout << "; ballmouse bridge, serial " << entry.serial_number
                << " (see `ballmouse bridge get`)";
    }
    std::cout << '\n';
    if (!device.descriptor_problem.empty())
      std::cout << "    " << device.descriptor_problem << '\n';
    std::cout << "    " << access_text(device) << '\n';
  }

  std::cout << "Serial ports\n";
  if (serial.empty()) std::cout << "  none found\n";
  for (const SerialPortInfo& port : serial) {
    std::cout << "  " << port.name;
    if (!port.description.empty()) std::cout << "  " << port.description;
    if (!port.usb_id.empty()) std::cout << "  (USB " << port.usb_id << ")";
    std::cout << '\n';
  }
  // libserialport lists no pseudo-terminals (docs/architecture.md §5.1).
  std::cout << "  (pseudo-terminals, such as `ballmouse emulate`'s, are not listed)\n";

  std::cout << "spacenavd\n  " << (spacenavd ? "answers on " : "not running: nothing answers on ")
            << kSpacenavdSocket << '\n';
}

int run_devices(bool json) {
  std::vector<input::HidSurveyEntry> hid;
  {
    const std::unique_ptr<input::HidBackend> backend = input::make_hidapi_backend();
    hid = input::survey_hid_devices(*backend);
  }
  const std::vector<SerialPortInfo> serial = list_serial_ports();
  const bool spacenavd = spacenavd_answers();
  if (json) {
    print_json(hid, serial, spacenavd);
  } else {
    print_text(hid, serial, spacenavd);
  }
  return 0;
}

}  // namespace

void add_devices_command(CLI::App& app, int& exit_code) {
  auto json = std::make_shared<bool>(false);
  CLI::App* command = app.add_subcommand(
      "devices", "List HID 6-DOF devices, serial ports, and whether spacenavd answers");
  command->add_flag("--json", *json, "Print one JSON object instead of text");
  command->callback([json, &exit_code] { exit_code = run_devices(*json); });
}

}  // namespace ballmouse
