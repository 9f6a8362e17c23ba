// A libspnav client for the differential test: prints what spacenavd delivers, in the JSON
// schema of `ballmouse decode`, until SECONDS have passed.
//   {"type":"motion","axes":[x,y,z,rx,ry,rz]}   {"type":"buttons","mask":N}
#include <spnav.h>
#include <sys/select.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: spnav_client SECONDS\n");
    return 2;
  }
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(std::atoi(argv[1]));
  if (spnav_open() == -1) {
    std::fprintf(stderr, "spnav_client: cannot connect to spacenavd\n");
    return 1;
  }
  unsigned mask = 0;
  while (std::chrono::steady_clock::now() < deadline) {
    fd_set fds;
    FD_ZERO(&fds);
    FD_SET(spnav_fd(), &fds);
    timeval timeout{0, 100000};
    if (select(spnav_fd() + 1, &fds, nullptr, nullptr, &timeout) <= 0) continue;
    spnav_event event;
    while (spnav_poll_event(&event)) {
      if (event.type == SPNAV_EVENT_MOTION) {
        std::printf("{\"type\":\"motion\",\"axes\":[%d,%d,%d,%d,%d,%d]}\n", event.motion.x,
                    event.motion.y, event.motion.z, event.motion.rx, event.motion.ry,
                    event.motion.rz);
      } else if (event.type == SPNAV_EVENT_BUTTON) {
        const unsigned bit = 1u << event.button.bnum;
        mask = event.button.press ? (mask | bit) : (mask & ~bit);
        std::printf("{\"type\":\"buttons\",\"mask\":%u}\n", mask);
      }
    }
    std::fflush(stdout);
  }
  spnav_close();
  return 0;
}
