#include "host/sculpt/reuse_freed_memory.h"

#include <malloc.h>

namespace ballmouse::sculpt {

void reuse_freed_memory() {
  // glibc's largest heap-allocated block (larger ones are mapped and unmapped each time).
  mallopt(M_MMAP_THRESHOLD, 32 << 20);
  mallopt(M_TRIM_THRESHOLD, 1 << 30);
}

}  // namespace ballmouse::sculpt
