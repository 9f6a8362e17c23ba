#include "hid_enumeration.h"

#include <algorithm>
#include <cstdio>

#include "hid_device_table.h"
#include "hid_layout.h"

namespace ballmouse::input {
namespace {

bool is_multi_axis_controller(const HidDeviceEntry& entry) {
  return entry.usage_page == kGenericDesktopPage && entry.usage == kMultiAxisControllerUsage;
}

bool is_allowed_without_usage(const HidDeviceEntry& entry, std::span<const UsbId> extra_ids) {
  if (entry.usage_page != 0 || entry.usage != 0) return false;
  if (is_6dof_vendor_product(entry.vendor_id, entry.product_id)) return true;
  return std::any_of(extra_ids.begin(), extra_ids.end(), [&entry](const UsbId& id) {
    return id.vendor == entry.vendor_id && id.product == entry.product_id;
  });
}

}  // namespace

std::vector<HidDeviceEntry> select_6dof_devices(std::span<const HidDeviceEntry> entries,
                                                std::span<const UsbId> extra_ids) {
  std::vector<HidDeviceEntry> selected;
  for (const HidDeviceEntry& entry : entries) {
    if (is_known_non_6dof(entry.vendor_id, entry.product_id)) continue;
    if (!is_multi_axis_controller(entry) && !is_allowed_without_usage(entry, extra_ids)) continue;
    const bool listed = std::any_of(selected.begin(), selected.end(),
                                    [&entry](const auto& kept) { return kept.path == entry.path; });
    if (!listed) selected.push_back(entry);
  }
  return selected;
}

bool is_ballmouse_bridge(const HidDeviceEntry& entry) {
  return entry.serial_number.starts_with("ballmouse");
}

std::string vendor_product_text(std::uint16_t vendor_id, std::uint16_t product_id) {
  char text[16];
  std::snprintf(text, sizeof text, "%04x:%04x", vendor_id, product_id);
  return text;
}

std::string device_label(const HidDeviceEntry& entry) {
  return vendor_product_text(entry.vendor_id, entry.product_id) + " " + entry.path;
}

std::string device_name(const HidDeviceEntry& entry) {
  std::string name = entry.manufacturer;
  if (!entry.product.empty()) name += (name.empty() ? "" : " ") + entry.product;
  if (!name.empty()) return name;
  if (const HidKnownDevice* known = find_known_hid_device(entry.vendor_id, entry.product_id)) {
    return known->name;
  }
  return "unknown device";
}

}  // namespace ballmouse::input
