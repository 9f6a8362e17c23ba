// Large blocks in transparent huge pages. A 1M-vertex mesh lives in a few dozen arrays of several
// megabytes, and touching them 4 KiB page by 4 KiB page cost half the time of opening a
// 1M-triangle file on the project's 2-core VM (a page fault costs microseconds in a VM). Debian
// hands out 2 MiB pages only where asked (transparent_hugepage "madvise"), so blocks of 8 MiB or
// more are aligned to 2 MiB and asked for them: 512 times fewer faults. Smaller blocks stay as
// malloc makes them, as they would waste too much of their last huge page.
//
// Linked into the sculptor and the benchmarks that time it, not into the libraries.
#include <sys/mman.h>

#include <cstdlib>
#include <new>

namespace {

constexpr std::size_t kHugePage = std::size_t{2} << 20;
constexpr std::size_t kLarge = 4 * kHugePage;

void* allocate(std::size_t size) {
  if (size < kLarge) return std::malloc(size == 0 ? 1 : size);
  const std::size_t rounded = (size + kHugePage - 1) & ~(kHugePage - 1);
  void* block = std::aligned_alloc(kHugePage, rounded);
  if (block != nullptr) ::madvise(block, rounded, MADV_HUGEPAGE);
  return block;
}

void* allocate_or_throw(std::size_t size) {
  for (;;) {
    if (void* block = allocate(size)) return block;
    const std::new_handler handler = std::get_new_handler();
    if (handler == nullptr) throw std::bad_alloc();
    handler();
  }
}

}  // namespace

void* operator new(std::size_t size) {
  return allocate_or_throw(size);
}
void* operator new[](std::size_t size) {
  return allocate_or_throw(size);
}
void operator delete(void* block) noexcept {
  std::free(block);
}
void operator delete[](void* block) noexcept {
  std::free(block);
}
void operator delete(void* block, std::size_t) noexcept {
  std::free(block);
}
void operator delete[](void* block, std::size_t) noexcept {
  std::free(block);
}
