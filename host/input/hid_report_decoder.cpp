#include "hid_report_decoder.h"

#include <algorithm>
#include <limits>

namespace ballmouse::input {
namespace {

// Little-endian bit order (docs/hid-devices.md conventions); the caller keeps offset + size within
// payload.
std::uint64_t read_bits(std::span<const std::uint8_t> payload, std::uint32_t offset,
                        std::uint32_t size) {
  std::uint64_t value = 0;
  for (std::uint32_t i = 0; i < size; ++i) {
    const std::uint32_t bit = offset + i;
    if ((payload[bit / 8] >> (bit % 8) & 1) != 0) value |= std::uint64_t{1} << i;
  }
  return value;
}

bool fits(std::span<const std::uint8_t> payload, std::uint64_t offset, std::uint64_t size) {
  return size <= 32 && offset + size <= std::uint64_t{payload.size()} * 8;
}

// A negative logical minimum makes the field signed (docs/hid-devices.md §6.3).
std::int64_t field_value(std::uint64_t bits, std::uint32_t size, bool is_signed) {
  if (is_signed && size != 0 && (bits >> (size - 1) & 1) != 0) {
    return static_cast<std::int64_t>(bits) - (std::int64_t{1} << size);
  }
  return static_cast<std::int64_t>(bits);
}

std::int16_t clamp_to_int16(std::int64_t value) {
  return static_cast<std::int16_t>(std::clamp<std::int64_t>(
      value, std::numeric_limits<std::int16_t>::min(), std::numeric_limits<std::int16_t>::max()));
}

void press(HidUsage usage, ButtonSet& buttons) {
  if (usage_page_of(usage) != kButtonPage) return;
  // Button usage 0 means "no button"; ButtonSet ignores it, and those above 256.
  buttons.set(usage_id_of(usage));
}

ButtonSet field_buttons(const HidField& field, std::span<const std::uint8_t> payload) {
  ButtonSet buttons;
  for (std::uint32_t i = 0; i < field.count; ++i) {
    const std::uint64_t offset = field.bit_offset + std::uint64_t{i} * field.bit_size;
    if (!fits(payload, offset, field.bit_size)) break;
    const std::int64_t value =
        field_value(read_bits(payload, static_cast<std::uint32_t>(offset), field.bit_size),
                    field.bit_size, field.is_signed());
    if (field.is_variable()) {
      if (value == 0) continue;
      if (const std::optional<HidUsage> usage = field.variable_usage(i)) press(*usage, buttons);
    } else {
      const std::int64_t index = value - field.logical_minimum;
      if (index < 0) continue;
      const std::optional<HidUsage> usage = field.usage_at(static_cast<std::uint64_t>(index));
      if (usage) press(*usage, buttons);
    }
  }
  return buttons;
}

}  // namespace

std::string button_mask_decimal(const ButtonSet& buttons) {
  constexpr std::size_t kWords = ButtonSet::kMaxButton / 32;
  std::array<std::uint32_t, kWords> words{};  // most significant first
  for (const int number : buttons) {
    const auto bit = static_cast<std::size_t>(number - 1);
    words[kWords - 1 - bit / 32] |= std::uint32_t{1} << (bit % 32);
  }
  std::string digits;
  while (std::any_of(words.begin(), words.end(), [](std::uint32_t word) { return word != 0; })) {
    std::uint64_t remainder = 0;
    for (std::uint32_t& word : words) {
      const std::uint64_t value = remainder << 32 | word;
      word = static_cast<std::uint32_t>(value / 10);
      remainder = value % 10;
    }
    digits.insert(digits.begin(), static_cast<char>('0' + remainder));
  }
  return digits.empty() ? "0" : digits;
}

HidReportDecoder::HidReportDecoder(HidLayout layout, const AxisMap& frame)
    : layout_(std::move(layout)),
      frame_(frame),
      guess_settled_(layout_.origin != HidLayoutOrigin::guess),
      axis_reports_(layout_.axis_reports()),
      axis_report_seen_(axis_reports_.size(), false),
      field_buttons_(layout_.button_fields.size()) {}

HidReportDecoder::Update HidReportDecoder::decode(std::span<const std::uint8_t> report) {
  std::uint8_t report_id = 0;
  std::span<const std::uint8_t> payload = report;
  if (layout_.uses_report_ids) {
    if (report.empty()) return {};
    report_id = report[0];
    payload = report.subspan(1);
  }
  settle_guess(report_id, payload.size());
  const auto declared =
      std::find_if(layout_.input_reports.begin(), layout_.input_reports.end(),
                   [report_id](const HidReport& candidate) { return candidate.id == report_id; });
  if (declared == layout_.input_reports.end() || payload.size() < declared->payload_bytes()) {
    return {};
  }
  Update update;
  update.motion = decode_axes(report_id, payload);
  update.buttons = decode_buttons(report_id, payload);
  return update;
}

// An unknown device without a descriptor is taken as split until report 1 proves it combined
// by bringing all six axes (docs/hid-devices.md §6.2).
void HidReportDecoder::settle_guess(std::uint8_t report_id, std::size_t payload_length) {
  if (guess_settled_) return;
  if (report_id == 2) {
    guess_settled_ = true;
    return;
  }
  constexpr std::size_t kCombinedPayload = kAxisCount * 2;
  if (report_id != 1 || payload_length < kCombinedPayload) return;
  guess_settled_ = true;
  const HidLayout combined = standard_hid_layout(HidLayoutShape::combined, 0, 0, layout_.origin);
  layout_.axes = combined.axes;
  std::erase_if(layout_.input_reports,
                [](const HidReport& report) { return report.id == 1 || report.id == 2; });
  layout_.input_reports.push_back(combined.input_reports.front());
  axis_reports_ = layout_.axis_reports();
  axis_report_seen_.assign(axis_reports_.size(), false);
}

bool HidReportDecoder::decode_axes(std::uint8_t report_id, std::span<const std::uint8_t> payload) {
  bool carries_axes = false;
  for (int axis = 0; axis < kAxisCount; ++axis) {
    const std::optional<HidAxisField>& field = layout_.axes[axis];
    if (!field || field->report_id != report_id) continue;
    if (!fits(payload, field->bit_offset, field->bit_size)) continue;
    const std::int64_t value = field_value(read_bits(payload, field->bit_offset, field->bit_size),
                                           field->bit_size, field->logical_minimum < 0);
    hid_axes_[axis] = clamp_to_int16(value);
    carries_axes = true;
  }
  if (!carries_axes) return false;
  const auto position = std::find(axis_reports_.begin(), axis_reports_.end(), report_id);
  axis_report_seen_[position - axis_reports_.begin()] = true;
  if (std::find(axis_report_seen_.begin(), axis_report_seen_.end(), false) !=
      axis_report_seen_.end()) {
    return false;
  }
  apply_axis_map(frame_, hid_axes_.data(), canonical_.data());
  return true;
}

bool HidReportDecoder::decode_buttons(std::uint8_t report_id,
                                      std::span<const std::uint8_t> payload) {
  bool carries_buttons = false;
  for (std::size_t i = 0; i < layout_.button_fields.size(); ++i) {
    const HidField& field = layout_.button_fields[i];
    if (field.report_id != report_id) continue;
    field_buttons_[i] = field_buttons(field, payload);
    carries_buttons = true;
  }
  if (!carries_buttons) return false;
  ButtonSet all;
  for (const ButtonSet& buttons : field_buttons_)
    all |= buttons;
  if (all == buttons_) return false;
  buttons_ = all;
  return true;
}

}  // namespace ballmouse::input
