// The USB host, played through simavr's USB ioctls (docs/testing.md §5.4): bus resets, control
// transfers stage by stage with NAK retries, a 1 ms interrupt IN poll like a real host's, and
// the SOF and VBUS the model lacks (§5.6.1, §5.6.2).
//
// The host also watches the firmware's endpoint registers, so that each report it reads carries
// the cycle at which the firmware made it readable (the bank released), not only the cycle of
// the poll that found it.
#pragma once

#include <array>
#include <cstdint>
#include <deque>
#include <vector>

#include "board.h"
#include "usb_requests.h"

namespace ballmouse::sim {

enum class Outcome { ok, stall, timeout, not_configured };

const char* outcome_name(Outcome outcome);

struct ControlResult {
  Outcome outcome = Outcome::timeout;
  std::vector<std::uint8_t> data;  // the data stage of a control read

  bool ok() const { return outcome == Outcome::ok; }
};

struct InputReport {
  std::vector<std::uint8_t> bytes;  // as on the bus: report ID first (numbered reports)
  Cycles readable_at;               // the firmware released the bank
  Cycles read_at;                   // the poll took it
};

class UsbHost {
 public:
  // Linux gives a device 5 s per control transfer; firmware that answers at all does so within
  // microseconds, so a shorter limit keeps failing runs short.
  static constexpr Cycles kControlTimeout = milliseconds(500);
  // Full-speed frames: the SOF period and the host's interrupt poll (bInterval 1 ms).
  static constexpr Cycles kFrame = milliseconds(1);

  explicit UsbHost(Board& board);

  // DETACH cleared: the device pulled D+ up (docs/testing.md §5.4.1, USB_IRQ_ATTACH).
  bool attached() const { return attached_; }
  int attach_count() const { return attach_count_; }
  int detach_count() const { return detach_count_; }
  Cycles attached_at() const { return attached_at_; }

  // A bus reset: the model clears endpoints 1-4 and raises EORSTI; the host forgets the
  // device's configuration and stops polling.
  void bus_reset();

  // Control read: SETUP, IN data packets up to setup.length or a short packet, OUT status.
  ControlResult control_read(const SetupPacket& setup, Cycles timeout = kControlTimeout);
  // Control write: SETUP, OUT data packets (none when data is empty), IN status.
  ControlResult control_write(const SetupPacket& setup, const std::vector<std::uint8_t>& data = {},
                              Cycles timeout = kControlTimeout);
  // A control read abandoned after `packets` data packets: no more data, no status stage.
  ControlResult control_read_abandoned(const SetupPacket& setup, int packets,
                                       Cycles timeout = kControlTimeout);
  // The status stage of a control write completed at this cycle (for SET_ADDRESS ordering).
  Cycles last_status_stage_at() const { return last_status_stage_at_; }
  // bMaxPacketSize0, once the device descriptor has told it; 8 until then, as Linux assumes.
  void set_ep0_size(std::uint8_t size) { ep0_size_ = size; }
  std::uint8_t ep0_size() const { return ep0_size_; }

  // Polls the interrupt IN endpoint once per frame from now on (after SET_CONFIGURATION).
  void start_polling(std::uint8_t endpoint_address);
  void stop_polling();
  bool polling() const { return polling_; }
  // Reports polled and not yet taken, oldest first.
  std::deque<InputReport>& reports() { return reports_; }
  std::vector<InputReport> take_reports();
  // One IN token now, outside the frame schedule. NAK gives Outcome::timeout.
  Outcome poll_now(std::uint8_t endpoint_address, InputReport* report);
  // Interrupt OUT: one packet, retried on NAK until the timeout.
  Outcome interrupt_write(std::uint8_t endpoint_address, const std::vector<std::uint8_t>& data,
                          Cycles timeout = kControlTimeout);
  int stalls_seen() const { return stalls_; }

  // UDADDR as the firmware left it, and when it last set ADDEN.
  std::uint8_t device_address() const;
  Cycles address_enabled_at() const { return address_enabled_at_; }

 private:
  int transfer(std::uint32_t request, std::uint8_t pipe, std::uint8_t* buffer, std::uint32_t* size);
  Outcome wait_out(std::uint8_t pipe, const std::uint8_t* data, std::uint32_t size,
                   Cycles deadline);
  Outcome wait_in(std::uint8_t pipe, std::vector<std::uint8_t>& data, Cycles deadline);
  Outcome send_setup(const SetupPacket& setup, Cycles deadline);
  std::uint8_t endpoint_register(std::uint8_t endpoint, std::uint16_t address);
  bool endpoint_enabled(std::uint8_t endpoint);
  void frame();
  void raise_general_interrupt();
  void forget_device();

  Board& board_;
  bool attached_ = false;
  int attach_count_ = 0;
  int detach_count_ = 0;
  Cycles attached_at_ = 0;
  std::uint8_t ep0_size_ = 64;
  bool polling_ = false;
  std::uint8_t poll_endpoint_ = 0;
  std::deque<InputReport> reports_;
  // Per endpoint 1-4: when the firmware released an IN bank that no poll has read yet.
  std::array<std::deque<Cycles>, 5> released_;
  std::uint16_t frame_number_ = 0;
  int stalls_ = 0;
  Cycles last_status_stage_at_ = 0;
  Cycles address_enabled_at_ = 0;
};

}  // namespace ballmouse::sim
