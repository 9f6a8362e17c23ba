#include "hid_descriptor_parser.h"

#include <algorithm>

namespace ballmouse::input {
namespace {

// Item types and tags (HID 1.11, 6.2.2.2 to 6.2.2.8).
constexpr std::uint8_t kMainItem = 0;
constexpr std::uint8_t kGlobalItem = 1;
constexpr std::uint8_t kLocalItem = 2;
constexpr std::uint8_t kLongItemPrefix = 0xFE;

constexpr std::uint8_t kInputTag = 0x8;
constexpr std::uint8_t kOutputTag = 0x9;
constexpr std::uint8_t kCollectionTag = 0xA;
constexpr std::uint8_t kFeatureTag = 0xB;
constexpr std::uint8_t kEndCollectionTag = 0xC;

constexpr std::uint8_t kUsagePageTag = 0x0;
constexpr std::uint8_t kLogicalMinimumTag = 0x1;
constexpr std::uint8_t kLogicalMaximumTag = 0x2;
constexpr std::uint8_t kPhysicalMinimumTag = 0x3;
constexpr std::uint8_t kPhysicalMaximumTag = 0x4;
constexpr std::uint8_t kUnitExponentTag = 0x5;
constexpr std::uint8_t kUnitTag = 0x6;
constexpr std::uint8_t kReportSizeTag = 0x7;
constexpr std::uint8_t kReportIdTag = 0x8;
constexpr std::uint8_t kReportCountTag = 0x9;
constexpr std::uint8_t kPushTag = 0xA;
constexpr std::uint8_t kPopTag = 0xB;

constexpr std::uint8_t kUsageTag = 0x0;
constexpr std::uint8_t kUsageMinimumTag = 0x1;
constexpr std::uint8_t kUsageMaximumTag = 0x2;
constexpr std::uint8_t kDelimiterTag = 0xA;

constexpr std::uint32_t kMaxReportBits = kHidMaxReportBytes * 8;

// Item data as written: little-endian, 0, 1, 2 or 4 bytes.
struct ItemData {
  std::uint32_t value = 0;
  std::uint8_t size = 0;

  std::int64_t as_signed() const {
    switch (size) {
      case 1:
        return static_cast<std::int8_t>(value);
      case 2:
        return static_cast<std::int16_t>(value);
      case 4:
        return static_cast<std::int32_t>(value);
      default:
        return 0;
    }
  }
};

// A minimum is signed as written; a maximum that reads negative over a minimum that does not is
// an unsigned value in too few bytes (docs/hid-devices.md §6.3).
std::int64_t maximum_value(const ItemData& maximum, std::int64_t minimum) {
  const std::int64_t value = maximum.as_signed();
  return value < 0 && minimum >= 0 ? static_cast<std::int64_t>(maximum.value) : value;
}

// The exponent is a 4-bit two's complement nibble in one byte (HID 1.11, 6.2.2.7); wider data
// is read as a plain signed number.
std::int32_t unit_exponent_value(const ItemData& data) {
  if (data.size == 1 && data.value <= 0x0F) {
    return data.value >= 8 ? static_cast<std::int32_t>(data.value) - 16
                           : static_cast<std::int32_t>(data.value);
  }
  return static_cast<std::int32_t>(data.as_signed());
}

struct GlobalState {
  std::uint32_t usage_page = 0;
  ItemData logical_minimum;
  ItemData logical_maximum;
  ItemData physical_minimum;
  ItemData physical_maximum;
  ItemData unit_exponent;
  std::uint32_t unit = 0;
  std::uint32_t report_size = 0;
  std::uint32_t report_id = 0;
  std::uint32_t report_count = 0;
};

// A Usage or a Usage Minimum..Maximum pair, kept as written until the main item, because a 1-
// or 2-byte usage takes the usage page in force there (docs/hid-devices.md §6.3).
struct LocalUsage {
  ItemData first;
  ItemData last;
};

struct LocalState {
  std::vector<LocalUsage> usages;
  std::optional<ItemData> usage_minimum;
  std::optional<ItemData> usage_maximum;
  bool in_delimiter = false;
  bool delimiter_usage_taken = false;
};

struct OpenCollection {
  HidUsage usage;
};

std::string hex(std::uint32_t value) {
  static constexpr char kDigits[] = "0123456789ABCDEF";
  std::string text;
  do {
    text.insert(text.begin(), kDigits[value & 0xF]);
    value >>= 4;
  } while (value != 0);
  if (text.size() % 2 != 0) text.insert(text.begin(), '0');
  return "0x" + text;
}

class Parser {
 public:
  Parser(std::span<const std::uint8_t> bytes, HidDescriptor& descriptor, HidParseError& error)
      : bytes_(bytes), descriptor_(descriptor), error_(error) {}

  bool run() {
    descriptor_ = HidDescriptor{};
    while (position_ < bytes_.size()) {
      item_offset_ = position_;
      const std::uint8_t prefix = bytes_[position_];
      if (prefix == kLongItemPrefix) {
        if (!skip_long_item()) return false;
        continue;
      }
      const std::uint8_t size_code = prefix & 0x03;
      ItemData data;
      data.size = size_code == 3 ? 4 : size_code;
      if (bytes_.size() - position_ - 1 < data.size) {
        return fail("item " + hex(prefix) + " needs " + std::to_string(data.size) +
                    " data bytes but the descriptor ends after " +
                    std::to_string(bytes_.size() - position_ - 1));
      }
      for (std::uint8_t i = 0; i < data.size; ++i) {
        data.value |= static_cast<std::uint32_t>(bytes_[position_ + 1 + i]) << (8 * i);
      }
      position_ += 1u + data.size;

      const std::uint8_t type = prefix >> 2 & 0x03;
      const std::uint8_t tag = prefix >> 4;
      bool ok = false;
      switch (type) {
        case kMainItem:
          ok = main_item(tag, data);
          break;
        case kGlobalItem:
          ok = global_item(tag, data);
          break;
        case kLocalItem:
          ok = local_item(tag, data);
          break;
        default:
          ok = fail("reserved item type in item " + hex(prefix));
          break;
      }
      if (!ok) return false;
    }
    item_offset_ = bytes_.size();
    if (!collections_.empty()) {
      return fail(std::to_string(collections_.size()) + " collection(s) left open at the end");
    }
    return true;
  }

 private:
  bool fail(std::string what) {
    error_.what = std::move(what);
    error_.offset = item_offset_;
    return false;
  }

  // Long items (prefix 0xFE, data size, tag, data) carry no meaning for input: skipped.
  bool skip_long_item() {
    if (bytes_.size() - position_ < 3) return fail("long item header runs past the end");
    const std::size_t data_size = bytes_[position_ + 1];
    if (bytes_.size() - position_ - 3 < data_size) {
      return fail("long item of " + std::to_string(data_size) + " data bytes runs past the end");
    }
    position_ += 3 + data_size;
    return true;
  }

  bool main_item(std::uint8_t tag, const ItemData& data) {
    bool ok = true;
    switch (tag) {
      case kInputTag:
        ok = add_field(HidReportType::input, data.value);
        break;
      case kOutputTag:
        ok = add_field(HidReportType::output, data.value);
        break;
      case kFeatureTag:
        ok = add_field(HidReportType::feature, data.value);
        break;
      case kCollectionTag:
        ok = open_collection();
        break;
      case kEndCollectionTag:
        if (collections_.empty()) return fail("End Collection with no open collection");
        collections_.pop_back();
        break;
      default:
        return fail("unknown main item tag " + hex(tag));
    }
    local_ = LocalState{};
    return ok;
  }

  bool open_collection() {
    if (collections_.size() >= kHidMaxCollectionDepth) {
      return fail("collections nested deeper than " + std::to_string(kHidMaxCollectionDepth));
    }
    std::vector<HidUsageRange> usages;
    resolve_usages(usages);
    const HidUsage usage = usages.empty() ? 0 : usages.front().first;
    if (collections_.empty()) descriptor_.applications.push_back(usage);
    collections_.push_back(OpenCollection{usage});
    return true;
  }

  bool add_field(HidReportType type, std::uint32_t flags) {
    if (descriptor_.uses_report_ids && global_.report_id == 0) {
      return fail(std::string(report_type_name(type)) +
                  " item without a Report ID in a descriptor that uses report IDs");
    }
    const bool constant = (flags & kHidConstant) != 0;
    if (!constant && global_.report_size > kHidMaxDataFieldBits) {
      return fail("Report Size " + std::to_string(global_.report_size) + " over " +
                  std::to_string(kHidMaxDataFieldBits) + " bits for a data field");
    }
    const auto id = static_cast<std::uint8_t>(global_.report_id);
    const std::uint64_t bits = std::uint64_t{global_.report_size} * global_.report_count;
    HidReport* report = find_or_add_report(type, id, bits != 0);
    if (bits == 0) return true;
    const std::uint64_t end = std::uint64_t{report->bit_length} + bits;
    if (end > kMaxReportBits) {
      return fail(std::string(report_type_name(type)) + " report " + std::to_string(id) +
                  " longer than " + std::to_string(kHidMaxReportBytes) + " bytes");
    }

    HidField field;
    field.type = type;
    field.report_id = id;
    field.bit_offset = report->bit_length;
    field.bit_size = global_.report_size;
    field.count = global_.report_count;
    field.flags = flags;
    field.logical_minimum = global_.logical_minimum.as_signed();
    field.logical_maximum = maximum_value(global_.logical_maximum, field.logical_minimum);
    field.physical_minimum = global_.physical_minimum.as_signed();
    field.physical_maximum = maximum_value(global_.physical_maximum, field.physical_minimum);
    field.unit_exponent = unit_exponent_value(global_.unit_exponent);
    field.unit = global_.unit;
    resolve_usages(field.usages);
    field.application = collections_.empty() ? 0 : collections_.front().usage;
    report->bit_length = static_cast<std::uint32_t>(end);
    descriptor_.fields.push_back(std::move(field));
    return true;
  }

  HidReport* find_or_add_report(HidReportType type, std::uint8_t id, bool add) {
    for (HidReport& report : descriptor_.reports) {
      if (report.type == type && report.id == id) return &report;
    }
    if (!add) return nullptr;
    descriptor_.reports.push_back(HidReport{type, id, 0});
    return &descriptor_.reports.back();
  }

  HidUsage resolve(const ItemData& usage) const {
    if (usage.size == 4) return usage.value;
    return hid_usage(static_cast<std::uint16_t>(global_.usage_page), usage_id_of(usage.value));
  }

  void resolve_usages(std::vector<HidUsageRange>& out) const {
    for (const LocalUsage& usage : local_.usages) {
      out.push_back(HidUsageRange{resolve(usage.first), resolve(usage.last)});
    }
  }

  bool global_item(std::uint8_t tag, const ItemData& data) {
    switch (tag) {
      case kUsagePageTag:
        global_.usage_page = data.value;
        return true;
      case kLogicalMinimumTag:
        global_.logical_minimum = data;
        return true;
      case kLogicalMaximumTag:
        global_.logical_maximum = data;
        return true;
      case kPhysicalMinimumTag:
        global_.physical_minimum = data;
        return true;
      case kPhysicalMaximumTag:
        global_.physical_maximum = data;
        return true;
      case kUnitExponentTag:
        global_.unit_exponent = data;
        return true;
      case kUnitTag:
        global_.unit = data.value;
        return true;
      case kReportSizeTag:
        global_.report_size = data.value;
        return true;
      case kReportIdTag:
        return report_id(data.value);
      case kReportCountTag:
        if (data.value > kHidMaxReportCount) {
          return fail("Report Count " + std::to_string(data.value) + " beyond the limit of " +
                      std::to_string(kHidMaxReportCount));
        }
        global_.report_count = data.value;
        return true;
      case kPushTag:
        if (stack_.size() >= kHidMaxPushDepth) {
          return fail("Push beyond the stack depth of " + std::to_string(kHidMaxPushDepth));
        }
        stack_.push_back(global_);
        return true;
      case kPopTag:
        if (stack_.empty()) return fail("Pop with an empty stack");
        global_ = stack_.back();
        stack_.pop_back();
        return true;
      default:
        return fail("unknown global item tag " + hex(tag));
    }
  }

  bool report_id(std::uint32_t id) {
    if (id == 0) return fail("Report ID 0");
    if (id > 0xFF) return fail("Report ID " + std::to_string(id) + " beyond 255");
    if (!descriptor_.uses_report_ids) {
      const bool fields_without_id = std::any_of(
          descriptor_.reports.begin(), descriptor_.reports.end(),
          [](const HidReport& report) { return report.id == 0 && report.bit_length != 0; });
      if (fields_without_id) return fail("Report ID after fields declared without one");
    }
    descriptor_.uses_report_ids = true;
    global_.report_id = id;
    return true;
  }

  bool local_item(std::uint8_t tag, const ItemData& data) {
    switch (tag) {
      case kUsageTag:
        return add_local_usage(data, data);
      case kUsageMinimumTag:
        local_.usage_minimum = data;
        return complete_range();
      case kUsageMaximumTag:
        local_.usage_maximum = data;
        return complete_range();
      case kDelimiterTag:
        // Alternative usages for one control (HID 1.11, 6.2.2.8): the first one stands.
        local_.in_delimiter = data.value == 1;
        local_.delimiter_usage_taken = false;
        return true;
      default:
        // Designators and strings say nothing about where data lies.
        return true;
    }
  }

  bool complete_range() {
    if (!local_.usage_minimum || !local_.usage_maximum) return true;
    const ItemData minimum = *local_.usage_minimum;
    const ItemData maximum = *local_.usage_maximum;
    local_.usage_minimum.reset();
    local_.usage_maximum.reset();
    if (resolve(maximum) < resolve(minimum)) return fail("Usage Maximum below Usage Minimum");
    return add_local_usage(minimum, maximum);
  }

  bool add_local_usage(const ItemData& first, const ItemData& last) {
    if (local_.in_delimiter) {
      if (local_.delimiter_usage_taken) return true;
      local_.delimiter_usage_taken = true;
    }
    if (local_.usages.size() >= kHidMaxLocalUsages) {
      return fail("more than " + std::to_string(kHidMaxLocalUsages) +
                  " usages before one main item");
    }
    local_.usages.push_back(LocalUsage{first, last});
    return true;
  }

  std::span<const std::uint8_t> bytes_;
  HidDescriptor& descriptor_;
  HidParseError& error_;
  std::size_t position_ = 0;
  std::size_t item_offset_ = 0;
  GlobalState global_;
  std::vector<GlobalState> stack_;
  LocalState local_;
  std::vector<OpenCollection> collections_;
};

}  // namespace

const char* report_type_name(HidReportType type) {
  switch (type) {
    case HidReportType::input:
      return "input";
    case HidReportType::output:
      return "output";
    case HidReportType::feature:
      return "feature";
  }
  return "?";
}

std::optional<HidUsage> HidField::usage_at(std::uint64_t index) const {
  for (const HidUsageRange& range : usages) {
    const std::uint64_t size = std::uint64_t{range.last} - range.first + 1;
    if (index < size) return static_cast<HidUsage>(range.first + index);
    index -= size;
  }
  return std::nullopt;
}

std::optional<HidUsage> HidField::variable_usage(std::uint32_t index) const {
  if (usages.empty()) return std::nullopt;
  if (const std::optional<HidUsage> usage = usage_at(index)) return usage;
  return usages.back().last;
}

const HidReport* HidDescriptor::find_report(HidReportType type, std::uint8_t id) const {
  for (const HidReport& report : reports) {
    if (report.type == type && report.id == id) return &report;
  }
  return nullptr;
}

std::string HidParseError::to_string() const {
  return what + " at byte " + std::to_string(offset);
}

bool parse_hid_descriptor(std::span<const std::uint8_t> bytes, HidDescriptor& descriptor,
                          HidParseError& error) {
  return Parser(bytes, descriptor, error).run();
}

}  // namespace ballmouse::input
