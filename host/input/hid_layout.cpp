#include "hid_layout.h"

#include <algorithm>
#include <cstdio>

namespace ballmouse::input {
namespace {

constexpr HidUsage kMultiAxisController = hid_usage(kGenericDesktopPage, kMultiAxisControllerUsage);
constexpr std::int64_t kStandardAxisMaximum = 350;  // docs/hid-devices.md §2.1
constexpr std::uint32_t kStandardAxisBits = 16;
constexpr std::uint8_t kStandardButtonReport = 3;

std::optional<int> axis_index(HidUsage usage) {
  if (usage_page_of(usage) != kGenericDesktopPage) return std::nullopt;
  const int id = usage_id_of(usage);
  if (id < kFirstAxisUsage || id >= kFirstAxisUsage + kAxisCount) return std::nullopt;
  return id - kFirstAxisUsage;
}

bool has_button_usage(const HidField& field) {
  return std::any_of(field.usages.begin(), field.usages.end(), [](const HidUsageRange& range) {
    return usage_page_of(range.first) <= kButtonPage && kButtonPage <= usage_page_of(range.last);
  });
}

void locate_axes(const HidField& field, HidLayout& layout) {
  for (std::uint32_t i = 0; i < field.count; ++i) {
    const std::optional<HidUsage> usage = field.variable_usage(i);
    if (!usage) return;
    const std::optional<int> axis = axis_index(*usage);
    if (!axis || layout.axes[*axis]) continue;
    layout.axes[*axis] = HidAxisField{field.report_id,       field.bit_offset + i * field.bit_size,
                                      field.bit_size,        field.logical_minimum,
                                      field.logical_maximum, field.is_relative()};
  }
}

HidField button_bitmap(std::uint8_t report_id, std::uint32_t first_bit, std::uint32_t count) {
  HidField field;
  field.report_id = report_id;
  field.bit_offset = first_bit;
  field.bit_size = 1;
  field.count = count;
  field.flags = kHidVariable;
  field.logical_maximum = 1;
  field.usages.push_back(
      HidUsageRange{hid_usage(kButtonPage, static_cast<std::uint16_t>(first_bit + 1)),
                    hid_usage(kButtonPage, static_cast<std::uint16_t>(first_bit + count))});
  return field;
}

// Six 16-bit key numbers on the Button page, 0 meaning none (docs/hid-devices.md §2.4).
HidField key_number_array(std::uint8_t report_id) {
  HidField field;
  field.report_id = report_id;
  field.bit_size = 16;
  field.count = 6;
  field.logical_maximum = 255;
  field.usages.push_back(HidUsageRange{hid_usage(kButtonPage, 0), hid_usage(kButtonPage, 255)});
  return field;
}

std::string report_name(std::uint8_t id) {
  char text[16];
  std::snprintf(text, sizeof text, id < 10 ? "report %u" : "report 0x%02X", id);
  return text;
}

std::string bit_span(std::uint32_t first, std::uint32_t bits) {
  if (bits == 1) return "bit " + std::to_string(first);
  return "bits " + std::to_string(first) + "-" + std::to_string(first + bits - 1);
}

// The Button usages of a bitmap's values, as runs: "usages 1-3, 5".
std::string bitmap_usages(const HidField& field) {
  std::string text;
  std::uint32_t i = 0;
  while (i < field.count) {
    const std::optional<HidUsage> usage = field.variable_usage(i);
    if (!usage || usage_page_of(*usage) != kButtonPage) {
      ++i;
      continue;
    }
    std::uint32_t run = 1;
    while (i + run < field.count && field.variable_usage(i + run) == *usage + run)
      ++run;
    if (!text.empty()) text += ", ";
    text += std::to_string(usage_id_of(*usage));
    if (run > 1) text += "-" + std::to_string(usage_id_of(*usage) + run - 1);
    i += run;
  }
  return text;
}

std::string axis_reports_text(const std::vector<std::uint8_t>& reports) {
  std::string text;
  for (std::size_t i = 0; i < reports.size(); ++i) {
    if (i != 0) text += i + 1 == reports.size() ? " and " : ", ";
    text += std::to_string(reports[i]);
  }
  return text;
}

}  // namespace

const char* layout_origin_name(HidLayoutOrigin origin) {
  switch (origin) {
    case HidLayoutOrigin::descriptor:
      return "descriptor";
    case HidLayoutOrigin::table:
      return "table";
    case HidLayoutOrigin::guess:
      return "guess";
  }
  return "?";
}

bool HidLayout::has_axes() const {
  return std::any_of(axes.begin(), axes.end(), [](const auto& axis) { return axis.has_value(); });
}

std::vector<std::uint8_t> HidLayout::axis_reports() const {
  std::vector<std::uint8_t> reports;
  for (const std::optional<HidAxisField>& axis : axes) {
    if (axis && std::find(reports.begin(), reports.end(), axis->report_id) == reports.end()) {
      reports.push_back(axis->report_id);
    }
  }
  std::sort(reports.begin(), reports.end());
  return reports;
}

HidLayout find_hid_layout(const HidDescriptor& descriptor) {
  HidLayout layout;
  layout.origin = HidLayoutOrigin::descriptor;
  layout.uses_report_ids = descriptor.uses_report_ids;
  for (const HidReport& report : descriptor.reports) {
    if (report.type == HidReportType::input) layout.input_reports.push_back(report);
  }
  const bool multi_axis = std::find(descriptor.applications.begin(), descriptor.applications.end(),
                                    kMultiAxisController) != descriptor.applications.end();
  for (const HidField& field : descriptor.fields) {
    if (field.type != HidReportType::input || field.is_constant()) continue;
    if (multi_axis && field.application != kMultiAxisController) continue;
    if (field.is_variable()) locate_axes(field, layout);
    if (has_button_usage(field)) layout.button_fields.push_back(field);
  }
  return layout;
}

HidLayout standard_hid_layout(HidLayoutShape shape, std::uint32_t button_usages,
                              std::uint8_t button_array_report, HidLayoutOrigin origin) {
  HidLayout layout;
  layout.origin = origin;
  layout.uses_report_ids = true;
  for (int axis = 0; axis < kAxisCount; ++axis) {
    const bool rotation = axis >= 3;
    const bool second_report = shape == HidLayoutShape::split && rotation;
    const int slot = shape == HidLayoutShape::split ? axis % 3 : axis;
    layout.axes[axis] = HidAxisField{static_cast<std::uint8_t>(second_report ? 2 : 1),
                                     static_cast<std::uint32_t>(slot) * kStandardAxisBits,
                                     kStandardAxisBits,
                                     -kStandardAxisMaximum,
                                     kStandardAxisMaximum,
                                     false};
  }
  if (shape == HidLayoutShape::split) {
    layout.input_reports.push_back(HidReport{HidReportType::input, 1, 3 * kStandardAxisBits});
    layout.input_reports.push_back(HidReport{HidReportType::input, 2, 3 * kStandardAxisBits});
  } else {
    layout.input_reports.push_back(HidReport{HidReportType::input, 1, 6 * kStandardAxisBits});
  }

  std::uint32_t button_bits = 0;
  for (std::uint32_t bit = 0; bit < 32;) {
    if ((button_usages >> bit & 1) == 0) {
      ++bit;
      continue;
    }
    std::uint32_t run = 1;
    while (bit + run < 32 && (button_usages >> (bit + run) & 1) != 0)
      ++run;
    layout.button_fields.push_back(button_bitmap(kStandardButtonReport, bit, run));
    button_bits = bit + run;
    bit += run;
  }
  if (button_bits != 0) {
    layout.input_reports.push_back(
        HidReport{HidReportType::input, kStandardButtonReport, button_bits});
  }
  if (button_array_report != 0) {
    layout.button_fields.push_back(key_number_array(button_array_report));
    layout.input_reports.push_back(HidReport{HidReportType::input, button_array_report, 6 * 16});
  }
  return layout;
}

std::string describe_layout(const HidLayout& layout) {
  static constexpr const char* kAxisNames[kAxisCount] = {"X", "Y", "Z", "Rx", "Ry", "Rz"};
  const std::vector<std::uint8_t> reports = layout.axis_reports();
  std::string text;
  if (reports.empty()) {
    text = "no axes";
  } else {
    text =
        reports.size() > 1 ? "split layout, axes in reports " : "combined layout, axes in report ";
    text += axis_reports_text(reports);
  }
  text += std::string(", from the ") + layout_origin_name(layout.origin) + "\n";
  for (int axis = 0; axis < kAxisCount; ++axis) {
    const std::optional<HidAxisField>& field = layout.axes[axis];
    if (!field) continue;
    text += std::string("  ") + kAxisNames[axis] + ": " + report_name(field->report_id) + ", " +
            bit_span(field->bit_offset, field->bit_size) + ", logical " +
            std::to_string(field->logical_minimum) + ".." + std::to_string(field->logical_maximum) +
            (field->relative ? ", relative" : "") + "\n";
  }
  for (const HidField& field : layout.button_fields) {
    if (field.is_variable()) {
      const std::string usages = bitmap_usages(field);
      const bool one = usages.find_first_of(",-") == std::string::npos;
      text += "  buttons: " + report_name(field.report_id) + ", " +
              bit_span(field.bit_offset, field.bit_size * field.count) +
              (one ? ": usage " : ": usages ") + usages + "\n";
    } else {
      text += "  key numbers: " + report_name(field.report_id) + ", " +
              std::to_string(field.count) + " x " + std::to_string(field.bit_size) +
              " bits from bit " + std::to_string(field.bit_offset) + "\n";
    }
  }
  return text;
}

}  // namespace ballmouse::input
