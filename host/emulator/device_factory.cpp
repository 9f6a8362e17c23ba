#include "device.h"

namespace ballmouse::emulator {

namespace {

// One row per emulated device; its family's file knows the unit itself.
struct EmulatedModel {
  std::string_view short_name;
  std::unique_ptr<Device> (*make)(std::string_view short_name);
  // A host that knows the unit asks it for the compressed data format (docs/protocols.md §2.4).
  bool prefers_compressed;
};

std::unique_ptr<Device> make_spaceball(std::string_view short_name) {
  return make_spaceball_device(short_name);
}

const EmulatedModel kEmulatedModels[] = {
    {"4000flx", make_spaceball, false},
    {"3003", make_spaceball, false},
    {"2003", make_spaceball, false},
    {"magellan", make_magellan_device, false},
    {"magellan-turbo", make_magellan_device, true},
    {"spaceball5000", make_magellan_device, true},
    {"spaceorb", make_spaceorb_device, false},
};

const EmulatedModel* find_model(std::string_view short_name) {
  for (const EmulatedModel& model : kEmulatedModels) {
    if (model.short_name == short_name) return &model;
  }
  return nullptr;
}

}  // namespace

std::unique_ptr<Device> make_device(std::string_view short_name) {
  const EmulatedModel* model = find_model(short_name);
  return model ? model->make(short_name) : nullptr;
}

std::vector<std::string> device_short_names() {
  std::vector<std::string> names;
  for (const EmulatedModel& model : kEmulatedModels)
    names.emplace_back(model.short_name);
  return names;
}

bool prefers_compressed(std::string_view short_name) {
  const EmulatedModel* model = find_model(short_name);
  return model && model->prefers_compressed;
}

}  // namespace ballmouse::emulator
