#include "host/emulator/pty_link.h"

#include <fcntl.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>

namespace ballmouse::emulator {
namespace {

TEST(PtyLink, BytesCrossBetweenTheSlavePathAndTheMaster) {
  PtyLink pty;
  const auto link =
      std::filesystem::temp_directory_path() / ("ballmouse-pty-test-" + std::to_string(getpid()));
  pty.link_at(link);
  ASSERT_TRUE(std::filesystem::is_symlink(link));

  const int port = open(link.c_str(), O_RDWR | O_NOCTTY);
  ASSERT_GE(port, 0);
  ASSERT_EQ(write(port, "\r@RESET\r", 8), 8);
  char received[16] = {};
  ssize_t count = 0;
  for (int tries = 0; tries < 100 && count < 8; ++tries) {
    const ssize_t got = read(pty.master_fd(), received + count, sizeof received - count);
    if (got > 0) count += got;
    usleep(1000);
  }
  EXPECT_EQ(std::string(received, static_cast<std::size_t>(count)), "\r@RESET\r");

  ASSERT_EQ(write(pty.master_fd(), "\x11\r@1", 4), 4);
  char reply[4] = {};
  EXPECT_EQ(read(port, reply, sizeof reply), 4);
  EXPECT_EQ(std::string(reply, 4), "\x11\r@1");
  close(port);
}

TEST(PtyLink, RefusesToReplaceARegularFileAndRemovesItsLink) {
  const auto path =
      std::filesystem::temp_directory_path() / ("ballmouse-pty-file-" + std::to_string(getpid()));
  {
    std::FILE* file = std::fopen(path.c_str(), "w");
    std::fclose(file);
  }
  {
    PtyLink pty;
    EXPECT_THROW(pty.link_at(path), std::system_error);
  }
  EXPECT_TRUE(std::filesystem::is_regular_file(path));
  std::filesystem::remove(path);

  const auto link =
      std::filesystem::temp_directory_path() / ("ballmouse-pty-gone-" + std::to_string(getpid()));
  {
    PtyLink pty;
    pty.link_at(link);
  }
  EXPECT_FALSE(std::filesystem::exists(std::filesystem::symlink_status(link)));
}

}  // namespace
}  // namespace ballmouse::emulator
