// libFuzzer target: the PLY, ASCII and binary in both byte orders reader over arbitrary bytes, with
// the round trip of mesh_round_trip.h.
#include "host/sculpt/read_ply.h"
#include "mesh_round_trip.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace ballmouse::sculpt;
  fuzz::check_reader(data, size, MeshFormat::ply, read_ply);
  return 0;
}
