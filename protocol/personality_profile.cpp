#include "personality_profile.h"

namespace ballmouse {

PersonalityProfile personality_row(const PersonalityTable& table, uint8_t index) {
  PersonalityProfile profile;
  flash_copy(&profile, &table.rows[index], sizeof profile);
  return profile;
}

bool find_personality(const PersonalityTable& table, Personality personality,
                      PersonalityProfile* profile) {
  for (uint8_t i = 0; i < table.count; ++i) {
    const PersonalityProfile row = personality_row(table, i);
    if (row.personality == personality) {
      *profile = row;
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
