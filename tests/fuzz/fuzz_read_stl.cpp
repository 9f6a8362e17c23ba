// libFuzzer target: the STL, ASCII and binary reader over arbitrary bytes, with the round trip of
// mesh_round_trip.h.
#include "host/sculpt/read_stl.h"
#include "mesh_round_trip.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace ballmouse::sculpt;
  fuzz::check_reader(data, size, MeshFormat::stl, read_stl);
  return 0;
}
