#include "personality_profile.h"

namespace ballmouse {

PersonalityProfile personality_row(const PersonalityTable& table, uint8_t index) {
  PersonalityProfile profile;
  flash_copy(&profile, &table.rows[index], sizeof profile);
  return profile;
}

// Compares each row's personality where it lies, in flash, so that a search keeps no row on the
// stack: the settings path that asks runs at the deepest point of the firmware's stack.
bool find_personality(const PersonalityTable& table, Personality personality,
                      PersonalityProfile* profile) {
  for (uint8_t i = 0; i < table.count; ++i) {
    const auto* field = reinterpret_cast<const uint8_t*>(&table.rows[i].personality);
    if (flash_byte(field) == static_cast<uint8_t>(personality)) {
      if (profile != nullptr) flash_copy(profile, &table.rows[i], sizeof *profile);
      return true;
    }
  }
  return false;
}

PersonalityProfile personality_profile(Personality personality) {
  PersonalityProfile profile = personality_row(kPersonalityTable, 0);
  find_personality(kPersonalityTable, personality, &profile);
  return profile;
}

const PersonalityIdentity& personality_identity(const PersonalityProfile& profile,
                                                ProUsbId pro_usb_id) {
  const uint8_t index = static_cast<uint8_t>(pro_usb_id);
  return profile.identities[index < kProUsbIdCount ? index : 0];
}

}  // namespace ballmouse
