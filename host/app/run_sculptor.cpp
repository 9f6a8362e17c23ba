#include "host/app/run_sculptor.h"

#include <iostream>
#include <stdexcept>

#include "host/app/sculptor_app.h"

namespace ballmouse::app {
namespace {

// A scripted run that names no device reads none: nothing from outside may change its result.
bool wants_device(const SculptorOptions& options) {
  if (options.no_device) return false;
  return !options.exit_after_replay || input::names_a_source(options.device);
}

}  // namespace

int run_sculptor(const SculptorOptions& options) {
  std::unique_ptr<input::Source> device;
  if (wants_device(options)) {
    try {
      device = input::open_source(options.device);
    } catch (const std::exception& error) {
      std::cerr << "ballmouse-sculpt: " << error.what() << '\n';
      return 1;
    }
  }
  SculptorApp app(options, std::move(device));
  return app.run();
}

}  // namespace ballmouse::app
