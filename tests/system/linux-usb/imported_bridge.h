// The simulated bridge as the one device a USB/IP client imports (docs/testing.md §6.6, §6.7):
// every URB goes to the simulated ATmega32U4 and its answer comes back as the RET_SUBMIT.
//
//  - Control transfers run stage by stage through the harness's USB host, in simulated time.
//  - Interrupt IN URBs wait, as a NAK would, until the firmware has a report: the endpoint is
//    polled once per simulated frame while an URB is pending, never otherwise.
//  - An endpoint the configuration does not declare STALLs.
//  - What vhci-hcd does itself (the port reset, SET_ADDRESS) is done here at import.
#pragma once

#include <cstdint>
#include <deque>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "tests/firmware/harness/simulated_bridge.h"
#include "usbip_wire.h"

namespace ballmouse::usbip {

class ImportedBridge {
 public:
  using Send = std::function<void(const std::vector<std::uint8_t>& bytes)>;
  using Log = std::function<void(const std::string& line)>;

  ImportedBridge(sim::SimulatedBridge& bridge, Send send, Log log);

  // Resets the bus and addresses the device, then reads what the import reply says about it.
  // Nothing (and `problem` says why) when the firmware does not attach or answer.
  std::optional<DeviceRecord> import(const std::string& bus_id, std::string& problem);
  // Takes every complete command from the front of `buffer`. False on a command no client
  // sends (the connection is then beyond repair).
  bool receive(std::vector<std::uint8_t>& buffer);
  // The client is gone: pending URBs are dropped and the endpoints no longer polled.
  void release();
  bool imported() const { return imported_; }
  // The firmware pulled its D+ pull-up since the import (a change of USB identity): for the
  // client the device is unplugged.
  bool detached_since_import() const;

 private:
  void submit(const SubmitCommand& command);
  void control(const SubmitCommand& command);
  void unlink(const UnlinkCommand& command);
  void poll_interrupt_in();
  void complete(const SubmitCommand& command, std::int32_t status,
                const std::vector<std::uint8_t>& in_data, std::int32_t out_taken = 0);

  sim::SimulatedBridge& bridge_;
  Send send_;
  Log log_;
  bool imported_ = false;
  int detaches_at_import_ = 0;
  std::uint8_t in_endpoint_ = 0;   // address with bit 7, 0 for none
  std::uint8_t out_endpoint_ = 0;  // 0 for none: the LED report then comes as SET_REPORT
  std::deque<SubmitCommand> pending_in_;
};

}  // namespace ballmouse::usbip
