// The program built without BALLMOUSE_GUI: only the headless path exists.
#include <iostream>

#include "host/app/run_sculptor.h"

namespace ballmouse::app {

int run_sculptor(const SculptorOptions&) {
  std::cerr << "ballmouse-sculpt: this build has no window (configured with BALLMOUSE_GUI=OFF); "
               "use --headless --replay SESSION.jsonl [--save OUT]\n";
  return 2;
}

}  // namespace ballmouse::app
