// Splitting a loop over independent items across the machine's cores. Each item's result is
// computed exactly as it would be in a plain loop, so the outcome never depends on the number
// of threads.
#pragma once

#include <algorithm>
#include <cstddef>
#include <thread>
#include <vector>

namespace ballmouse::sculpt {

// Below this many items per thread, starting a thread costs more than it saves.
inline constexpr size_t kMinItemsPerThread = 32 * 1024;

/// How many ranges parallel_parts splits count items into: one per core at most.
inline size_t parallel_part_count(size_t count) {
  const size_t cores = std::max(1u, std::thread::hardware_concurrency());
  return std::clamp<size_t>(count / kMinItemsPerThread, 1, cores);
}

/// Calls body(part, begin, end) for part 0 .. parallel_part_count(count) - 1 on disjoint
/// ranges that together cover [0, count) in order, each on a thread of its own (the calling
/// thread takes part 0), and returns when all are done.
template <typename Body>
void parallel_parts(size_t count, Body body) {
  const size_t parts = parallel_part_count(count);
  std::vector<std::thread> helpers;
  helpers.reserve(parts - 1);
  for (size_t part = 1; part < parts; ++part)
    helpers.emplace_back(body, part, count * part / parts, count * (part + 1) / parts);
  body(size_t{0}, size_t{0}, count / parts);
  for (std::thread& helper : helpers)
    helper.join();
}

/// parallel_parts without the part number: body(begin, end).
template <typename Body>
void parallel_for(size_t count, Body body) {
  parallel_parts(count, [&body](size_t, size_t begin, size_t end) { body(begin, end); });
}

}  // namespace ballmouse::sculpt
