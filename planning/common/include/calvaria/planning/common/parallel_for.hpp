#pragma once
// Internal: a loop over [0, n) shared among the machine's cores, for the per-point work of a
// comparison (a million closest-point searches). Each index is visited once; `body(begin, end)` must
// only write what belongs to its own indices.

#include <algorithm>
#include <cstddef>
#include <thread>
#include <vector>

namespace calvaria::detail {

template <class Body>
void parallelFor(std::size_t n, Body&& body, std::size_t smallestShare = 2048) {
  const std::size_t cores = std::max<std::size_t>(1, std::thread::hardware_concurrency());
  const std::size_t shares = std::clamp<std::size_t>(n / std::max<std::size_t>(1, smallestShare), 1, cores);
  if (shares == 1) {
    body(std::size_t{0}, n);
    return;
  }
  std::vector<std::thread> threads;
  threads.reserve(shares - 1);
  const std::size_t step = (n + shares - 1) / shares;
  for (std::size_t s = 1; s < shares; ++s)
    threads.emplace_back([&body, s, step, n] { body(std::min(n, s * step), std::min(n, (s + 1) * step)); });
  body(std::size_t{0}, std::min(n, step));
  for (std::thread& thread : threads) thread.join();
}

}  // namespace calvaria::detail
