#include "hid_device_survey.h"

#include "hid_descriptor_parser.h"
#include "hid_device_table.h"
#include "hid_enumeration.h"

namespace ballmouse::input {

HidLayout device_layout(HidBackend& backend, const HidDeviceEntry& entry,
                        std::string& descriptor_problem) {
  descriptor_problem.clear();
  if (const std::optional<std::vector<std::uint8_t>> bytes = backend.report_descriptor(entry)) {
    HidDescriptor descriptor;
    HidParseError error;
    if (parse_hid_descriptor(*bytes, descriptor, error)) return find_hid_layout(descriptor);
    descriptor_problem = "malformed report descriptor: " + error.to_string();
  }
  return fallback_layout(entry.vendor_id, entry.product_id, is_ballmouse_bridge(entry));
}

std::vector<HidSurveyEntry> survey_hid_devices(HidBackend& backend,
                                               std::span<const UsbId> extra_ids) {
  std::vector<HidSurveyEntry> survey;
  const std::vector<HidDeviceEntry> all = backend.enumerate();
  for (const HidDeviceEntry& entry : select_6dof_devices(all, extra_ids)) {
    HidSurveyEntry item;
    item.entry = entry;
    item.layout = device_layout(backend, entry, item.descriptor_problem);
    if (!item.layout.has_axes()) continue;
    HidOpenResult opened = backend.open(entry.path);
    item.access = opened.error;
    item.access_problem = opened.message;
    survey.push_back(std::move(item));
  }
  return survey;
}

}  // namespace ballmouse::input
