#include "firmware/app/settings_store.h"

#include "firmware/drivers/eeprom_store.h"

namespace ballmouse {
namespace {

constexpr uint16_t kSettingsAddress = 0;
static_assert(kBridgeSettingsLength <= kEepromStoreCapacity, "the record must fit the writer");

}  // namespace

BridgeSettings settings_load() {
  uint8_t record[kBridgeSettingsLength];
  eeprom_store_read(kSettingsAddress, record, sizeof record);
  BridgeSettings settings = default_bridge_settings();
  decode_bridge_settings(record, sizeof record, &settings);  // leaves the defaults on error
  return settings;
}

void settings_save(const BridgeSettings& settings) {
  uint8_t record[kBridgeSettingsLength];
  if (encode_bridge_settings(settings, record) == SettingsError::none) {
    eeprom_store_write(kSettingsAddress, record, sizeof record);
  }
}

}  // namespace ballmouse
