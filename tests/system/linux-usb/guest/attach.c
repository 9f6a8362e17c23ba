/* usbip_attach HOST PORT BUSID VHCI_PORT: imports BUSID from the USB/IP server at HOST:PORT and
 * hands the connection to vhci-hcd's port VHCI_PORT (docs/testing.md §6.6.1, §6.6.3), instead of
 * Debian's usbip, which needs libudev. Exits 0 once the kernel has the device, 1 otherwise, with
 * the reason on stderr. Statically linked for the test guest. */
#include <arpa/inet.h>
#include <netinet/in.h>
#include <netinet/tcp.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/socket.h>
#include <unistd.h>

enum {
  kOpRequestImport = 0x8003,
  kOpReplyImport = 0x0003,
  kVersion = 0x0111,
  kBusIdSize = 32,
  kRecordSize = 312,
};

static int fail(const char* what) {
  fprintf(stderr, "usbip_attach: %s\n", what);
  return 1;
}

static int read_all(int fd, uint8_t* buffer, size_t size) {
  size_t got = 0;
  while (got < size) {
    const ssize_t n = read(fd, buffer + got, size - got);
    if (n <= 0) return 0;
    got += (size_t)n;
  }
  return 1;
}

static uint32_t get32(const uint8_t* p) {
  return (uint32_t)p[0] << 24 | (uint32_t)p[1] << 16 | (uint32_t)p[2] << 8 | p[3];
}

int main(int argc, char** argv) {
  if (argc != 5) return fail("usage: usbip_attach HOST PORT BUSID VHCI_PORT");
  struct sockaddr_in server;
  memset(&server, 0, sizeof server);
  server.sin_family = AF_INET;
  server.sin_port = htons((uint16_t)atoi(argv[2]));
  if (inet_pton(AF_INET, argv[1], &server.sin_addr) != 1) return fail("bad host address");

  const int fd = socket(AF_INET, SOCK_STREAM, 0);
  const int one = 1;
  setsockopt(fd, IPPROTO_TCP, TCP_NODELAY, &one, sizeof one);
  if (connect(fd, (struct sockaddr*)&server, sizeof server) != 0) return fail("cannot connect");

  uint8_t request[8 + kBusIdSize];
  memset(request, 0, sizeof request);
  request[0] = kVersion >> 8;
  request[1] = kVersion & 0xFF;
  request[2] = kOpRequestImport >> 8;
  request[3] = kOpRequestImport & 0xFF;
  strncpy((char*)request + 8, argv[3], kBusIdSize - 1);
  if (write(fd, request, sizeof request) != (ssize_t)sizeof request) return fail("send failed");

  uint8_t reply[8 + kRecordSize];
  if (!read_all(fd, reply, 8)) return fail("no import reply");
  if ((reply[2] << 8 | reply[3]) != kOpReplyImport || get32(reply + 4) != 0) {
    return fail("import refused");
  }
  if (!read_all(fd, reply + 8, kRecordSize)) return fail("short device record");
  const uint8_t* record = reply + 8;
  const uint32_t devid = get32(record + 288) << 16 | get32(record + 292);
  const uint32_t speed = get32(record + 296);

  char line[64];
  const int length =
      snprintf(line, sizeof line, "%s %d %u %u\n", argv[4], fd, (unsigned)devid, (unsigned)speed);
  FILE* attach = fopen("/sys/devices/platform/vhci_hcd.0/attach", "w");
  if (!attach) return fail("cannot open vhci_hcd.0/attach");
  const int written = fwrite(line, 1, (size_t)length, attach) == (size_t)length;
  if (fclose(attach) != 0 || !written) return fail("vhci_hcd refused the attach line");
  printf("usbip_attach: %s attached on port %s (devid %u)\n", argv[3], argv[4], (unsigned)devid);
  return 0;
}
