// 10,000 hot-plug cycles of the emulated port: each serves a device on a new pty, a host opens
// the link, sends it a probe's first byte and closes it, and the port goes. Nothing may
// leak: the process's open descriptors and its resident memory stay where they were after the
// first thousand cycles (those settle the allocator and the thread stacks).
#include <dirent.h>
#include <fcntl.h>
#include <unistd.h>

#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include "host/emulator/emulated_port.h"

namespace ballmouse::emulator {
namespace {

constexpr int kCycles = 10000;
constexpr int kSettleCycles = 1000;
// Resident memory may move by a few pages with the allocator's bookkeeping, never by a cycle's
// worth times thousands.
constexpr long kRssSlackKib = 512;

// AddressSanitizer holds freed memory in quarantine, so there resident memory grows by design;
// the default build judges it, and LeakSanitizer checks leaks at exit.
#if defined(__has_feature)
constexpr bool kFreedMemoryIsQuarantined = __has_feature(address_sanitizer);
#else
constexpr bool kFreedMemoryIsQuarantined = false;
#endif

int open_descriptors() {
  int count = 0;
  DIR* folder = ::opendir("/proc/self/fd");
  if (folder == nullptr) return -1;
  while (const dirent* entry = ::readdir(folder)) {
    if (entry->d_name[0] != '.') ++count;
  }
  ::closedir(folder);
  return count - 1;  // the listing's own descriptor
}

long resident_kib() {
  std::ifstream status("/proc/self/status");
  std::string line;
  while (std::getline(status, line)) {
    if (line.rfind("VmRSS:", 0) == 0) return std::strtol(line.c_str() + 6, nullptr, 10);
  }
  return -1;
}

// One plug: the port comes, the host opens it and writes to it, then it goes. (The devices'
// banners come a quarter second or more after power-up, too slow to wait for 10,000 times.)
bool plug_once(const std::filesystem::path& link) {
  EmulatedPort port("spaceorb", "", link);
  const int fd = ::open(link.c_str(), O_RDWR | O_NOCTTY | O_CLOEXEC);
  if (fd < 0) return false;
  const bool written = ::write(fd, "\r", 1) == 1;
  ::close(fd);
  return written;
}

TEST(HotPlug, TenThousandCyclesLeakNoDescriptorAndNoMemory) {
  const std::filesystem::path folder =
      std::filesystem::temp_directory_path() / ("ballmouse-hot-plug-" + std::to_string(::getpid()));
  std::filesystem::create_directories(folder);
  const std::filesystem::path link = folder / "ttyEMULATED";
  int settled_descriptors = 0;
  long settled_kib = 0;
  for (int cycle = 1; cycle <= kCycles; ++cycle) {
    ASSERT_TRUE(plug_once(link)) << "cycle " << cycle << ": the link could not be written";
    ASSERT_FALSE(std::filesystem::exists(std::filesystem::symlink_status(link)))
        << "cycle " << cycle << ": the link outlived its port";
    if (cycle == kSettleCycles) {
      settled_descriptors = open_descriptors();
      settled_kib = resident_kib();
    }
  }
  const int descriptors = open_descriptors();
  const long kib = resident_kib();
  std::printf("after %d cycles: %d descriptors (%d at cycle %d), %ld KiB resident (%ld)\n", kCycles,
              descriptors, settled_descriptors, kSettleCycles, kib, settled_kib);
  EXPECT_EQ(descriptors, settled_descriptors);
  if (!kFreedMemoryIsQuarantined) {
    EXPECT_LE(kib, settled_kib + kRssSlackKib);
  }
  std::filesystem::remove_all(folder);
}

}  // namespace
}  // namespace ballmouse::emulator
