// Ctrl-C, SIGTERM and SIGHUP end a command's loop instead of the process, so it can restore the
// terminal and close its files.
#pragma once

namespace ballmouse {

void install_stop_handlers();
bool stop_requested();

}  // namespace ballmouse
