#pragma once
// A simple parallel loop over indices on a few std::threads (static interleaving).
// The body must not throw; each index is visited exactly once. threads <= 1 or fewer than 8
// indices: serial, in order. Used by the ILT (time points) and the batch studies (pipeline runs).

#include <algorithm>
#include <cstddef>
#include <thread>
#include <vector>

namespace flexteach {

template <typename Body>
void parallelFor(std::size_t count, int threads, Body&& body) {
  const std::size_t workers =
      std::max<std::size_t>(1, std::min<std::size_t>(static_cast<std::size_t>(threads), count));
  if (workers <= 1 || count < 8) {
    for (std::size_t i = 0; i < count; ++i) body(i);
    return;
  }
  std::vector<std::thread> pool;
  pool.reserve(workers - 1);
  for (std::size_t w = 1; w < workers; ++w) {
    pool.emplace_back([&body, w, workers, count] {
      for (std::size_t i = w; i < count; i += workers) body(i);
    });
  }
  for (std::size_t i = 0; i < count; i += workers) body(i);
  for (auto& th : pool) th.join();
}

}  // namespace flexteach
