#include "imported_bridge.h"

#include <algorithm>
#include <cstdio>

#include "tests/firmware/harness/enumeration.h"
#include "tests/firmware/harness/usb_descriptors.h"

namespace ballmouse::usbip {

namespace {

using sim::Cycles;

constexpr std::uint32_t kBusNumber = 1;
constexpr std::uint32_t kDeviceNumber = 2;
constexpr Cycles kAttachWithin = sim::milliseconds(3000);
constexpr std::uint8_t kInterruptTransfer = 3;  // bmAttributes bits 1-0

std::int32_t status_of(sim::Outcome outcome) {
  switch (outcome) {
    case sim::Outcome::ok:
      return kStatusOk;
    case sim::Outcome::stall:
      return kStatusStall;
    case sim::Outcome::timeout:
      return kStatusTimedOut;
    case sim::Outcome::not_configured:
      return kStatusNoDevice;
  }
  return kStatusNoDevice;
}

sim::SetupPacket setup_of(const std::array<std::uint8_t, 8>& bytes) {
  return {bytes[0], bytes[1], static_cast<std::uint16_t>(bytes[2] | bytes[3] << 8),
          static_cast<std::uint16_t>(bytes[4] | bytes[5] << 8),
          static_cast<std::uint16_t>(bytes[6] | bytes[7] << 8)};
}

std::string hex(const std::uint8_t* bytes, std::size_t size) {
  std::string text;
  char digits[4];
  for (std::size_t i = 0; i < size; ++i) {
    std::snprintf(digits, sizeof digits, "%02x", bytes[i]);
    text += digits;
  }
  return text;
}

}  // namespace

ImportedBridge::ImportedBridge(sim::SimulatedBridge& bridge, Send send, Log log)
    : bridge_(bridge), send_(std::move(send)), log_(std::move(log)) {
  bridge_.board().every(sim::UsbHost::kFrame, [this] {
    poll_interrupt_in();
    return true;
  });
}

bool ImportedBridge::detached_since_import() const {
  return imported_ && bridge_.usb().detach_count() != detaches_at_import_;
}

std::optional<DeviceRecord> ImportedBridge::import(const std::string& bus_id,
                                                   std::string& problem) {
  sim::Board& board = bridge_.board();
  sim::UsbHost& usb = bridge_.usb();
  if (!board.run_until([&] { return usb.attached(); }, board.now() + kAttachWithin)) {
    problem = "the bridge did not attach within 3 s";
    return std::nullopt;
  }
  // USB 2.0 7.1.7.3: a host lets a newly attached device settle before resetting it.
  board.run_until(usb.attached_at() + sim::kConnectDebounce);
  // vhci-hcd answers the port reset and SET_ADDRESS itself (docs/testing.md §6.7): the chip gets
  // them here.
  usb.bus_reset();
  board.run_for(sim::kResetRecovery);
  const sim::ControlResult addressed = usb.control_write(sim::set_address(sim::kDeviceAddress));
  board.run_for(sim::kSetAddressRecovery);
  const sim::ControlResult device_bytes =
      usb.control_read(sim::get_descriptor(sim::kDeviceDescriptor, 0, 18));
  const sim::ControlResult header =
      usb.control_read(sim::get_descriptor(sim::kConfigurationDescriptor, 0, 9));
  if (!addressed.ok() || !device_bytes.ok() || !header.ok() || header.data.size() < 4) {
    problem = "the bridge did not answer SET_ADDRESS and the descriptor reads";
    return std::nullopt;
  }
  const auto total = static_cast<std::uint16_t>(header.data[2] | header.data[3] << 8);
  const sim::ControlResult configuration_bytes =
      usb.control_read(sim::get_descriptor(sim::kConfigurationDescriptor, 0, total));
  std::vector<std::string> problems;
  const auto device = sim::parse_device_descriptor(device_bytes.data, problems);
  const auto configuration = configuration_bytes.ok() ? sim::parse_configuration_descriptor(
                                                            configuration_bytes.data, problems)
                                                      : std::nullopt;
  if (!device || !configuration) {
    problem = "the bridge's descriptors do not parse" +
              (problems.empty() ? std::string() : ": " + problems.front());
    return std::nullopt;
  }

  in_endpoint_ = 0;
  out_endpoint_ = 0;
  for (const sim::InterfaceDescriptor& interface : configuration->interfaces) {
    for (const sim::EndpointDescriptor& endpoint : interface.endpoints) {
      if ((endpoint.attributes & 3) != kInterruptTransfer) continue;
      (endpoint.address & 0x80 ? in_endpoint_ : out_endpoint_) = endpoint.address;
    }
  }
  pending_in_.clear();
  imported_ = true;
  detaches_at_import_ = usb.detach_count();

  char line[96];
  std::snprintf(line, sizeof line, "import %s: %04x:%04x, interrupt IN 0x%02x, OUT 0x%02x",
                bus_id.c_str(), device->vendor_id, device->product_id, in_endpoint_, out_endpoint_);
  log_(line);
  return DeviceRecord{"/ballmouse/simulated-bridge",
                      bus_id,
                      kBusNumber,
                      kDeviceNumber,
                      kSpeedFull,
                      device->vendor_id,
                      device->product_id,
                      device->device_version,
                      device->device_class,
                      device->device_subclass,
                      device->device_protocol,
                      0,  // not configured yet
                      device->configuration_count,
                      configuration->interface_count};
}

void ImportedBridge::release() {
  if (imported_)
    log_("connection closed; " + std::to_string(pending_in_.size()) + " interrupt URBs dropped");
  imported_ = false;
  pending_in_.clear();
}

bool ImportedBridge::receive(std::vector<std::uint8_t>& buffer) {
  while (imported_ && buffer.size() >= kUrbHeaderSize) {
    const UrbHeader header = parse_urb_header(buffer.data());
    std::size_t used = kUrbHeaderSize;
    if (header.command == kCmdSubmit) {
      const std::optional<SubmitCommand> command = parse_submit(buffer, &used);
      if (!command) return true;  // its OUT data is still on the way
      buffer.erase(buffer.begin(), buffer.begin() + static_cast<std::ptrdiff_t>(used));
      submit(*command);
    } else if (header.command == kCmdUnlink) {
      const UnlinkCommand command = parse_unlink(buffer.data());
      buffer.erase(buffer.begin(), buffer.begin() + kUrbHeaderSize);
      unlink(command);
    } else {
      log_("unknown USB/IP command " + std::to_string(header.command));
      return false;
    }
  }
  return true;
}

void ImportedBridge::submit(const SubmitCommand& command) {
  const std::uint32_t endpoint = command.header.endpoint;
  const bool in = command.header.direction == kDirectionIn;
  if (endpoint == 0) {
    control(command);
  } else if (in && in_endpoint_ != 0 && endpoint == (in_endpoint_ & 0x0Fu)) {
    pending_in_.push_back(command);
  } else if (!in && out_endpoint_ != 0 && endpoint == (out_endpoint_ & 0x0Fu)) {
    const sim::Outcome outcome = bridge_.usb().interrupt_write(out_endpoint_, command.data);
    complete(command, status_of(outcome), {},
             outcome == sim::Outcome::ok ? static_cast<std::int32_t>(command.data.size()) : 0);
  } else {
    log_("submit to undeclared endpoint " + std::to_string(endpoint) + (in ? " IN" : " OUT") +
         ": STALL");
    complete(command, kStatusStall, {});
  }
}

void ImportedBridge::control(const SubmitCommand& command) {
  const sim::SetupPacket setup = setup_of(command.setup);
  sim::ControlResult result;
  if (setup.request_type & sim::kDeviceToHost) {
    result = bridge_.usb().control_read(setup);
    // A negative buffer_length asks for nothing.
    const auto room = static_cast<std::size_t>(std::max(command.buffer_length, 0));
    if (result.data.size() > room) result.data.resize(room);
  } else {
    result = bridge_.usb().control_write(setup, command.data);
  }
  log_("control " + hex(command.setup.data(), command.setup.size()) + ": " +
       sim::outcome_name(result.outcome) + ", " +
       std::to_string(result.data.size() + command.data.size()) + " bytes");
  complete(command, status_of(result.outcome), result.data,
           result.ok() ? static_cast<std::int32_t>(command.data.size()) : 0);
}

void ImportedBridge::unlink(const UnlinkCommand& command) {
  // 7.3: an URB still held is dropped and never answered; one already answered has raced the
  // unlink, which then reports success.
  const auto held = std::find_if(pending_in_.begin(), pending_in_.end(), [&](const auto& urb) {
    return urb.header.seqnum == command.unlink_seqnum;
  });
  const bool was_held = held != pending_in_.end();
  if (was_held) pending_in_.erase(held);
  log_("unlink " + std::to_string(command.unlink_seqnum) +
       (was_held ? ": dropped" : ": already completed"));
  send_(ret_unlink(command, was_held ? kStatusUnlinked : kStatusOk));
}

void ImportedBridge::poll_interrupt_in() {
  if (!imported_ || pending_in_.empty() || detached_since_import()) return;
  sim::InputReport report;
  const sim::Outcome outcome = bridge_.usb().poll_now(in_endpoint_, &report);
  if (outcome == sim::Outcome::timeout || outcome == sim::Outcome::not_configured) return;
  const SubmitCommand command = pending_in_.front();
  pending_in_.pop_front();
  const auto room = static_cast<std::size_t>(std::max(command.buffer_length, 0));
  if (report.bytes.size() > room) report.bytes.resize(room);
  complete(command, status_of(outcome), report.bytes);
}

void ImportedBridge::complete(const SubmitCommand& command, std::int32_t status,
                              const std::vector<std::uint8_t>& in_data, std::int32_t out_taken) {
  const bool in = command.header.direction == kDirectionIn;
  const std::int32_t actual = in ? static_cast<std::int32_t>(in_data.size()) : out_taken;
  send_(ret_submit(command, status, actual, in ? in_data : std::vector<std::uint8_t>{}));
}

}  // namespace ballmouse::usbip
