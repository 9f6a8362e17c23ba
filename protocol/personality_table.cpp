#include "hid_descriptor.h"
#include "personality_profile.h"

namespace ballmouse {
namespace {

constexpr char kSpaceMouseProName[] BALLMOUSE_FLASH = "spacemouse-pro";
constexpr char kGenericName[] BALLMOUSE_FLASH = "generic";
constexpr char kThreeDconnexion[] BALLMOUSE_FLASH = "3Dconnexion";
constexpr char kBallmouse[] BALLMOUSE_FLASH = "ballmouse";
constexpr char kProWirelessProduct[] BALLMOUSE_FLASH = "SpaceMouse Pro Wireless";
constexpr char kProWiredProduct[] BALLMOUSE_FLASH = "SpaceMouse Pro";
constexpr char kGenericProduct[] BALLMOUSE_FLASH = "ballmouse bridge (test ID)";

// docs/bridge.md §4.3: keys 1-4, Esc, Ctrl, Alt, Shift, Menu, Fit, Top, Right, Front, Roll, Rotate
// lock.
constexpr uint8_t kSpaceMouseProUsageOfSerialButton[] BALLMOUSE_FLASH = {
    13, 14, 15, 16, 23, 26, 24, 25, 1, 2, 3, 5, 6, 9, 27};

// The SpaceMouse Pro's vendor features (docs/hid-devices.md §2.5), as its descriptor declares.
constexpr FeatureReportRange kSpaceMouseProFeatures[] BALLMOUSE_FLASH = {
    {0x05, 0x07, kOneByteFeature}, {0x08, 0x0A, kSevenByteFeature}, {0x0B, 0x0B, kOneByteFeature},
    {0x13, 0x13, kOneByteFeature}, {0x14, 0x14, kFourByteFeature},  {0x15, 0x15, kOneByteFeature},
};

// The usages report 3 declares. spacemouse-pro: exactly the SpaceMouse Pro's populated keys
// (docs/hid-devices.md §2.4); generic: usages 1..16, none of which Linux turns into mouse buttons
// (docs/hid-devices.md §1.1, docs/bridge.md §2).
constexpr PersonalityProfile kRows[] BALLMOUSE_FLASH = {
    {Personality::spacemouse_pro,
     kSpaceMouseProName,
     kThreeDconnexion,
     {{{0x256F, 0xC631}, kProWirelessProduct}, {{0x046D, 0xC62B}, kProWiredProduct}},
     kSpaceMouseProReportDescriptor,
     kSpaceMouseProReportDescriptorLength,
     kSpaceMouseProButtonReportLength,
     kSpaceMouseProButtonUsages,
     kSpaceMouseProUsageOfSerialButton,
     sizeof(kSpaceMouseProUsageOfSerialButton),
     kSpaceMouseProFeatures,
     sizeof(kSpaceMouseProFeatures) / sizeof(kSpaceMouseProFeatures[0])},
    // The pid.codes test ID 1209:0001 (docs/bridge.md §1).
    {Personality::generic,
     kGenericName,
     kBallmouse,
     {{{0x1209, 0x0001}, kGenericProduct}, {{0x1209, 0x0001}, kGenericProduct}},
     kGenericReportDescriptor,
     kGenericReportDescriptorLength,
     kGenericButtonReportLength,
     kGenericButtonUsages,
     nullptr,
     0,
     nullptr,
     0},
};

}  // namespace

const PersonalityTable kPersonalityTable = {kRows, sizeof(kRows) / sizeof(kRows[0])};

}  // namespace ballmouse
