#include "hid_source.h"

#include <algorithm>
#include <thread>

#include "hid_device_survey.h"
#include "hid_device_table.h"

namespace ballmouse::input {
namespace {

// docs/hid-devices.md §6.4 asks for 64 bytes; a bigger declared report gets what it needs.
constexpr std::size_t kMinimumReadBuffer = 64;

InputEvent make_event(InputEvent::Kind kind, std::string device) {
  InputEvent event;
  event.kind = kind;
  event.time = Clock::now();
  event.device = std::move(device);
  return event;
}

std::string layout_summary(const HidLayout& layout) {
  if (layout.origin == HidLayoutOrigin::guess) {
    return "no descriptor, layout guessed from the reports";
  }
  return std::string(layout.is_split() ? "split" : "combined") + " layout from the " +
         layout_origin_name(layout.origin);
}

std::size_t read_buffer_size(const HidLayout& layout) {
  std::size_t size = kMinimumReadBuffer;
  for (const HidReport& report : layout.input_reports) {
    size = std::max<std::size_t>(size, report.payload_bytes() + 1u);
  }
  return size;
}

int milliseconds_until(Clock::time_point until, Clock::time_point now) {
  const auto left = std::chrono::ceil<std::chrono::milliseconds>(until - now).count();
  return static_cast<int>(std::clamp<decltype(left)>(left, 1, 60'000));
}

}  // namespace

HidSource::HidSource(std::unique_ptr<HidBackend> backend, std::unique_ptr<HidRescanSignal> signal,
                     HidSourceOptions options)
    : backend_(std::move(backend)), signal_(std::move(signal)), options_(std::move(options)) {
  const Clock::time_point now = Clock::now();
  next_scan_ = now;
  retry_until_ = now;
}

std::string HidSource::describe() const {
  std::string text = "HID " + (options_.path.empty() ? "6-DOF device" : options_.path);
  if (device_) text += ": " + device_name(entry_) + " (" + device_label(entry_) + ")";
  return text;
}

bool HidSource::poll(std::vector<InputEvent>& out) {
  const Clock::time_point now = Clock::now();
  if (!device_) {
    if (signal_ && signal_->wait_until(now)) start_retrying(now);
    if (now >= next_scan_) scan(now, out);
  }
  while (device_) {
    const int length = device_->read(buffer_, 0);
    if (length < 0) {
      disconnect(out);
      break;
    }
    if (length == 0) break;
    handle_report(std::span(buffer_.data(), static_cast<std::size_t>(length)), out);
  }
  if (device_) decay_motion(Clock::now(), out);
  return true;
}

bool HidSource::wait(std::vector<InputEvent>& out, std::chrono::milliseconds timeout) {
  const Clock::time_point deadline = Clock::now() + timeout;
  const std::size_t before = out.size();
  while (true) {
    poll(out);
    const Clock::time_point now = Clock::now();
    if (out.size() > before || now >= deadline) return true;
    if (!device_) {
      const Clock::time_point wake = std::min(deadline, next_scan_);
      if (!signal_) {
        std::this_thread::sleep_until(wake);
      } else if (signal_->wait_until(wake)) {
        start_retrying(Clock::now());
      }
      continue;
    }
    Clock::time_point until = deadline;
    if (moving_) until = std::min(until, last_axis_report_ + options_.motion_timeout);
    const int length = device_->read(buffer_, milliseconds_until(until, now));
    if (length < 0) {
      disconnect(out);
    } else if (length > 0) {
      handle_report(std::span(buffer_.data(), static_cast<std::size_t>(length)), out);
    }
  }
}

void HidSource::scan(Clock::time_point now, std::vector<InputEvent>& out) {
  const std::vector<HidDeviceEntry> all = backend_->enumerate();
  const std::vector<HidDeviceEntry> devices = select_6dof_devices(all, options_.extra_ids);
  // A device that went away may come back with the same problem: say it again then.
  std::erase_if(reported_, [&devices](const auto& problem) {
    return !problem.first.empty() &&
           std::none_of(devices.begin(), devices.end(), [&problem](const HidDeviceEntry& entry) {
             return entry.path == problem.first;
           });
  });
  bool candidate = false;
  for (const HidDeviceEntry& entry : devices) {
    if (!options_.path.empty() && entry.path != options_.path) continue;
    candidate = true;
    if (try_open(entry, out)) {
      reported_.erase("");
      return;
    }
  }
  if (!candidate && now >= retry_until_) {
    report_problem("", options_.path,
                   options_.path.empty()
                       ? "no HID 6-DOF device found; waiting for one"
                       : "no HID 6-DOF device at " + options_.path + "; waiting for it",
                   out);
  }
  next_scan_ = now + (now < retry_until_ ? options_.retry_period : options_.rescan_period);
}

bool HidSource::try_open(const HidDeviceEntry& entry, std::vector<InputEvent>& out) {
  HidOpenResult opened = backend_->open(entry.path);
  if (!opened.device) {
    // Right after an arrival the node is often not there yet: only worth saying once that
    // has lasted.
    if (opened.error != HidOpenError::not_found || Clock::now() >= retry_until_) {
      report_problem(entry.path, device_label(entry), opened.message, out);
    }
    return false;
  }

  std::string descriptor_problem;
  HidLayout layout = device_layout(*backend_, entry, descriptor_problem);
  if (!descriptor_problem.empty()) {
    InputEvent problem = make_event(InputEvent::Kind::error, device_label(entry));
    problem.message = descriptor_problem + "; using the VID:PID table";
    out.push_back(std::move(problem));
  }
  // A receiver's keyboard or mouse interface, say (docs/hid-devices.md §6.1).
  if (!layout.has_axes()) return false;

  device_ = std::move(opened.device);
  entry_ = entry;
  buffer_.assign(read_buffer_size(layout), 0);
  InputEvent connected = make_event(InputEvent::Kind::connected, device_label(entry_));
  connected.message = device_name(entry_) +
                      (is_ballmouse_bridge(entry_) ? " (ballmouse bridge)" : "") + ", " +
                      layout_summary(layout);
  decoder_.emplace(std::move(layout), hid_frame_map(entry.vendor_id, entry.product_id));
  buttons_ = {};
  moving_ = false;
  reported_.erase(entry.path);
  out.push_back(std::move(connected));
  return true;
}

void HidSource::disconnect(std::vector<InputEvent>& out) {
  const std::string label = device_label(entry_);
  // Nothing more will come from it: let go of the cap and the keys.
  if (moving_) out.push_back(make_event(InputEvent::Kind::motion, label));
  if (buttons_.any()) out.push_back(make_event(InputEvent::Kind::buttons, label));
  InputEvent gone = make_event(InputEvent::Kind::disconnected, label);
  gone.message = device_name(entry_) + " unplugged";
  out.push_back(std::move(gone));
  device_.reset();
  decoder_.reset();
  moving_ = false;
  buttons_ = {};
  start_retrying(Clock::now());
}

void HidSource::start_retrying(Clock::time_point now) {
  retry_until_ = now + options_.retry_window;
  next_scan_ = now;
}

void HidSource::handle_report(std::span<const std::uint8_t> report, std::vector<InputEvent>& out) {
  const HidReportDecoder::Update update = decoder_->decode(report);
  if (update.motion) {
    InputEvent motion = make_event(InputEvent::Kind::motion, device_label(entry_));
    motion.axes = decoder_->axes();
    last_axis_report_ = motion.time;
    moving_ = std::any_of(motion.axes.begin(), motion.axes.end(),
                          [](std::int16_t value) { return value != 0; });
    out.push_back(std::move(motion));
  }
  if (update.buttons && decoder_->buttons() != buttons_) {
    buttons_ = decoder_->buttons();
    InputEvent buttons = make_event(InputEvent::Kind::buttons, device_label(entry_));
    buttons.buttons = buttons_;
    out.push_back(std::move(buttons));
  }
}

// Reports stopped with the cap off-centre (docs/hid-devices.md §5): take it as released.
void HidSource::decay_motion(Clock::time_point now, std::vector<InputEvent>& out) {
  if (!moving_ || now - last_axis_report_ < options_.motion_timeout) return;
  moving_ = false;
  out.push_back(make_event(InputEvent::Kind::motion, device_label(entry_)));
}

void HidSource::report_problem(const std::string& key, const std::string& device,
                               const std::string& message, std::vector<InputEvent>& out) {
  const auto known = reported_.find(key);
  if (known != reported_.end() && known->second == message) return;
  reported_[key] = message;
  InputEvent problem = make_event(InputEvent::Kind::error, device);
  problem.message = message;
  out.push_back(std::move(problem));
}

}  // namespace ballmouse::input
