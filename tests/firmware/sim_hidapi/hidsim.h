// A test-only hidapi (docs/testing.md §5.8): the hidapi 0.13 API of <hidapi/hidapi.h>, backed by
// the real bridge firmware running in simavr with an emulated serial device on its USART1.
// Link `ballmouse_sim_hidapi` in place of libhidapi-hidraw; the code under test cannot tell
// the difference at the API level. This header is the part hidapi lacks: how a test sets the
// simulation up and steers it.
//
// Setting up. configure() before hid_init() (or after hid_exit(), which forgets it): which
// firmware, which emulated model on the serial port, what the user does with it, and the EEPROM
// it starts with. Without configure(), hid_init() reads the environment instead:
//   BALLMOUSE_SIM_ELF       the firmware ELF (default: the one this build made)
//   BALLMOUSE_SIM_DEVICE    an emulator short name (4000flx, 3003, 2003, magellan,
//                           magellan-turbo, spaceball5000, spaceorb), or "none"; default 4000flx
//   BALLMOUSE_SIM_SCRIPT    a JSON-lines script (host/emulator/script.h), times from power-up
//   BALLMOUSE_SIM_WARM_UP_MS simulated time hid_init() runs after enumerating, default 0
// hid_init() powers the bridge up, enumerates it the way Linux does (docs/testing.md §5.4.3,
// every descriptor checked) and fails with hid_error(NULL) naming the problem if that fails.
//
// Time. Simulated time passes only inside calls that wait, never with the wall clock:
//  - hid_read_timeout() runs the simulation in 1 ms frames, the host polling the interrupt IN
//    endpoint once per frame like Linux's usbhid, until a report is queued or `milliseconds`
//    simulated milliseconds have passed; a call that finds nothing queued runs at least one
//    frame, so that a polling loop makes progress. -1 waits at most kBlockingReadLimitMs, then
//    returns 0.
//  - hid_read() is hid_read_timeout() with -1, or with 0 in non-blocking mode;
//  - control requests (features, hid_write, strings) take the simulated time the firmware takes
//    to answer them (microseconds);
//  - advance() runs the simulation for a given time, reports still being queued.
// As with hidraw, reports are queued per open handle (at most 64, later ones dropped when
// full) only while the handle is open, and the interrupt endpoint is polled only while some
// handle is open.
//
// Identity changes. When the bridge detaches (a new personality, a reset), open handles fail
// with -1 as a vanished hidraw device does; when it attaches again the simulated kernel
// enumerates it once more under a new path ("sim:1", "sim:2", ...).
//
// Threads. Every call, hidapi's and these, takes one lock, so that worker threads never touch
// simavr at once (docs/testing.md §5.6.12).
#pragma once

#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "host/emulator/script.h"
#include "tests/firmware/harness/simulated_bridge.h"

namespace ballmouse::hidsim {

constexpr int kBlockingReadLimitMs = 10'000;

struct Config {
  std::string elf_path;                      // empty: BALLMOUSE_SIM_ELF, else this build's
  std::string device_model = "4000flx";      // empty: nothing on the serial port
  std::vector<emulator::ScriptStep> script;  // times count from power-up
  std::vector<std::uint8_t> eeprom;          // empty: the chip's blank EEPROM
  emulator::Micros warm_up = 0;              // run by hid_init() after enumerating
};

// Takes effect at the next hid_init(). Throws std::logic_error between hid_init and hid_exit.
void configure(const Config& config);
// What hid_init() uses when configure() was not called.
Config config_from_environment();

// These need a running simulation (after hid_init); they throw std::logic_error otherwise.

// Runs the simulation for `duration` of simulated time.
void advance(emulator::Micros duration);
// A bus reset by the host, then enumeration again. Open handles stay valid, as Linux's
// usbhid keeps a device across a reset whose descriptors did not change.
void bus_reset();
// The bridge's USB cable: unplugged, open handles fail and hid_enumerate() finds nothing; the
// bus-powered bridge is off, so no simulated time passes until plug(). Plugged back, the bridge
// powers up again (EEPROM kept) and is enumerated before plug() returns.
void unplug();
void plug();
// The bridge's reset button: a power cycle with the cable in (EEPROM kept).
void reset_bridge();
// The report descriptor enumeration read, for the device at `path` (the host reads it through
// its own seam: host/input/hid_hidapi_backend.h). Nothing for an unknown or stale path.
std::optional<std::vector<std::uint8_t>> report_descriptor(std::string_view path);
// Runs `inspect` on the rig under the lock: the serial peer's record, the board, the USB host.
void with_bridge(const std::function<void(sim::SimulatedBridge& bridge)>& inspect);

}  // namespace ballmouse::hidsim
