#include "reference_reports.h"

#include "protocol/bridge_mapping.h"
#include "protocol/magellan_decoder.h"
#include "protocol/spaceball_decoder.h"
#include "protocol/spaceorb_decoder.h"

namespace ballmouse::sim {

namespace {

template <typename Decoder>
ExpectedReports decode(Family family, const std::string& bytes,
                       const std::vector<Cycles>& stop_bits, const BridgeSettings& settings) {
  Decoder decoder;
  ExpectedReports expected;
  EventBuffer events;
  for (std::size_t i = 0; i < bytes.size() && i < stop_bits.size(); ++i) {
    events.clear();
    decoder.feed(static_cast<std::uint8_t>(bytes[i]), events);
    for (std::uint8_t e = 0; e < events.count; ++e) {
      const Event& event = events.events[e];
      if (event.type == EventType::device && event.device.model != Model::unknown) {
        expected.model = event.device.model;
      } else if (event.type == EventType::motion) {
        ExpectedMotion motion{stop_bits[i], {}};
        map_motion(settings, family, event.axes, motion.hid.data());
        expected.motion.push_back(motion);
      } else if (event.type == EventType::buttons) {
        expected.buttons.push_back(
            {stop_bits[i], map_buttons(settings.personality, expected.model, event.mask)});
      }
    }
  }
  return expected;
}

}  // namespace

ExpectedReports expected_reports(Family family, const std::string& bytes,
                                 const std::vector<Cycles>& stop_bits,
                                 const BridgeSettings& settings) {
  switch (family) {
    case Family::spaceball:
      return decode<SpaceballDecoder>(family, bytes, stop_bits, settings);
    case Family::magellan:
      return decode<MagellanDecoder>(family, bytes, stop_bits, settings);
    case Family::spaceorb:
      return decode<SpaceOrbDecoder>(family, bytes, stop_bits, settings);
    case Family::unknown:
      break;
  }
  return {};
}

}  // namespace ballmouse::sim
