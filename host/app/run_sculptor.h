// The interactive sculptor: a window with the 3D view, the interface, the 6-DOF device and the
// mouse; also the scripted runs (--replay, --demo, --exit-after-replay) through the same path.
#pragma once

#include "host/app/sculptor_options.h"

namespace ballmouse::app {

/// @return the process exit status: 0 on success, 1 when a replay, save or capture failed or
///         no window could be opened
int run_sculptor(const SculptorOptions& options);

}  // namespace ballmouse::app
