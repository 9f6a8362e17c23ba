/* evdev_dump NAME SECONDS: finds the input device whose name contains NAME, prints its absolute
 * axes ABS_X..ABS_RZ with their ranges, then for SECONDS every key and absolute-axis event, one
 * line each, and "sync" at the end of each packet (one HID report), for the host to check:
 *   device /dev/input/event1 3Dconnexion SpaceMouse Pro Wireless
 *   abs 0 -350 350
 *   ready
 *   key 268 1
 *   abs-event 0 191
 *   sync
 * Statically linked for the test guest. */
#include <dirent.h>
#include <fcntl.h>
#include <linux/input.h>
#include <poll.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <unistd.h>

static double now_seconds(void) {
  struct timespec t;
  clock_gettime(CLOCK_MONOTONIC, &t);
  return (double)t.tv_sec + (double)t.tv_nsec / 1e9;
}

static int open_by_name(const char* wanted, char* path, size_t path_size, char* name,
                        size_t name_size) {
  DIR* dir = opendir("/dev/input");
  if (!dir) return -1;
  int found = -1;
  for (struct dirent* entry; found < 0 && (entry = readdir(dir)) != NULL;) {
    if (strncmp(entry->d_name, "event", 5) != 0) continue;
    snprintf(path, path_size, "/dev/input/%s", entry->d_name);
    const int fd = open(path, O_RDONLY | O_NONBLOCK);
    if (fd < 0) continue;
    memset(name, 0, name_size);
    if (ioctl(fd, EVIOCGNAME(name_size - 1), name) >= 0 && strstr(name, wanted)) {
      found = fd;
    } else {
      close(fd);
    }
  }
  closedir(dir);
  return found;
}

int main(int argc, char** argv) {
  if (argc != 3) {
    fprintf(stderr, "usage: evdev_dump NAME SECONDS\n");
    return 2;
  }
  char path[280];
  char name[256];
  const int fd = open_by_name(argv[1], path, sizeof path, name, sizeof name);
  if (fd < 0) {
    printf("no-device %s\n", argv[1]);
    return 1;
  }
  printf("device %s %s\n", path, name);
  for (int code = ABS_X; code <= ABS_RZ; ++code) {
    struct input_absinfo info;
    if (ioctl(fd, EVIOCGABS(code), &info) == 0) {
      printf("abs %d %d %d\n", code, info.minimum, info.maximum);
    } else {
      printf("abs %d missing\n", code);
    }
  }
  printf("ready\n");
  fflush(stdout);

  const double end = now_seconds() + atof(argv[2]);
  for (double left; (left = end - now_seconds()) > 0;) {
    struct pollfd wait = {fd, POLLIN, 0};
    if (poll(&wait, 1, (int)(left * 1000) + 1) <= 0) continue;
    struct input_event events[64];
    const ssize_t got = read(fd, events, sizeof events);
    if (got < 0) break;
    for (size_t i = 0; i < (size_t)got / sizeof events[0]; ++i) {
      if (events[i].type == EV_KEY) printf("key %u %d\n", events[i].code, events[i].value);
      if (events[i].type == EV_ABS) printf("abs-event %u %d\n", events[i].code, events[i].value);
      if (events[i].type == EV_SYN && events[i].code == SYN_REPORT) printf("sync\n");
    }
    fflush(stdout);
  }
  close(fd);
  return 0;
}
