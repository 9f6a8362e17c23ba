// Frame times and input latency for the stats overlay: how long each frame took, and how long
// each 6-DOF event waited from its arrival (InputEvent::time) to the buffer swap that showed it.
#pragma once

#include <chrono>
#include <deque>
#include <vector>

#include "host/app/render/scene_renderer.h"
#include "host/app/ui/sculptor_ui.h"

namespace ballmouse::app {

class FrameTiming {
 public:
  using Clock = std::chrono::steady_clock;

  /// @param keep_latencies  also keep every latency, for latency_samples() (the benchmark)
  explicit FrameTiming(bool keep_latencies = false) : keep_latencies_(keep_latencies) {}

  void frame_started(Clock::time_point now) {
    previous_frame_start_ = frame_start_;
    frame_start_ = now;
  }
  // A 6-DOF event that arrived at `arrival` was applied for the frame being drawn.
  void motion_applied(Clock::time_point arrival) { pending_arrivals_.push_back(arrival); }
  void frame_swapped(Clock::time_point now, const RenderStats& render);

  const FrameStats& stats() const { return stats_; }
  // Milliseconds from arrival to swap of every 6-DOF event shown, in order.
  const std::vector<double>& latency_samples() const { return latencies_; }
  // Of those, the events that arrived before the previous frame started: they missed the first
  // frame that could have shown them (the latency target is that none does).
  size_t late_events() const { return late_events_; }

 private:
  bool keep_latencies_;
  Clock::time_point frame_start_;
  Clock::time_point previous_frame_start_;
  std::vector<Clock::time_point> pending_arrivals_;
  std::deque<std::pair<Clock::time_point, double>> recent_frames_;  // the last second's
  std::vector<double> latencies_;
  size_t late_events_ = 0;
  FrameStats stats_;
};

}  // namespace ballmouse::app
