// What the 6-DOF device's events mean to the application: motion and buttons become session
// events (so they are recorded and replay identically), the rest updates the device panel.
#pragma once

#include <vector>

#include "host/app/ui/sculptor_ui.h"
#include "host/input/source.h"
#include "host/sculpt/session_event.h"

namespace ballmouse::app {

/// @param[in] event       from the device thread
/// @param[in,out] status  the device panel's view of the device
/// @param[out] session_events  receives the motion or buttons event, if the event is one
void route_device_event(const input::InputEvent& event, DeviceStatus& status,
                        std::vector<sculpt::SessionEvent>& session_events);

}  // namespace ballmouse::app
