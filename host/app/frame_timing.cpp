#include "host/app/frame_timing.h"

namespace ballmouse::app {
namespace {

double milliseconds(FrameTiming::Clock::duration duration) {
  return std::chrono::duration<double, std::milli>(duration).count();
}

}  // namespace

void FrameTiming::frame_swapped(Clock::time_point now, const RenderStats& render) {
  stats_.frame_ms = milliseconds(now - frame_start_);
  recent_frames_.emplace_back(now, stats_.frame_ms);
  while (recent_frames_.front().first < now - std::chrono::seconds(1))
    recent_frames_.pop_front();
  double sum = 0.0;
  for (const auto& frame : recent_frames_)
    sum += frame.second;
  stats_.frame_ms_average = sum / static_cast<double>(recent_frames_.size());
  stats_.triangles = render.triangles;
  stats_.uploaded_bytes = render.uploaded_bytes;
  // The oldest event of the frame waited longest: that is the figure the overlay shows.
  if (!pending_arrivals_.empty())
    stats_.input_latency_ms = milliseconds(now - pending_arrivals_.front());
  if (keep_latencies_)
    for (const Clock::time_point arrival : pending_arrivals_) {
      latencies_.push_back(milliseconds(now - arrival));
      late_events_ += arrival < previous_frame_start_;
    }
  pending_arrivals_.clear();
}

}  // namespace ballmouse::app
