#pragma once
// Peak heap memory of a benchmarked call, measured by interposing the C allocation functions of
// the bench binary (malloc, calloc, realloc, free and the aligned variants) over glibc's
// __libc_* implementations. Eigen allocates with std::malloc directly (not operator new), so
// counting operator new alone would miss the series; interposing malloc sees both, since the
// default operator new calls malloc. Sizes are malloc_usable_size() of each block (what the heap
// really holds, including rounding), so alloc and free always balance.
//
// Include this header in exactly ONE translation unit per executable (it defines the functions).
// Only for glibc (Debian 12); the counters are process-wide and thread-safe.

#include <malloc.h>

#include <atomic>
#include <cstddef>
#include <cstdint>

extern "C" {
void* __libc_malloc(std::size_t size) noexcept;
void* __libc_calloc(std::size_t count, std::size_t size) noexcept;
void* __libc_realloc(void* ptr, std::size_t size) noexcept;
void* __libc_memalign(std::size_t alignment, std::size_t size) noexcept;
void __libc_free(void* ptr) noexcept;
}

namespace flexteach::bench {

inline std::atomic<std::int64_t> g_heap_current{0};
inline std::atomic<std::int64_t> g_heap_peak{0};

inline void noteAlloc(void* p) {
  if (p == nullptr) return;
  const auto bytes = static_cast<std::int64_t>(malloc_usable_size(p));
  const std::int64_t now = g_heap_current.fetch_add(bytes, std::memory_order_relaxed) + bytes;
  std::int64_t peak = g_heap_peak.load(std::memory_order_relaxed);
  while (now > peak && !g_heap_peak.compare_exchange_weak(peak, now, std::memory_order_relaxed)) {
  }
}
inline void noteFree(void* p) {
  if (p == nullptr) return;
  g_heap_current.fetch_sub(static_cast<std::int64_t>(malloc_usable_size(p)),
                           std::memory_order_relaxed);
}

// Scope of one measurement: peak() is the largest heap growth above the level at construction.
class PeakScope {
 public:
  PeakScope() : base_(g_heap_current.load()) { g_heap_peak.store(base_); }
  [[nodiscard]] std::int64_t peak() const { return g_heap_peak.load() - base_; }

 private:
  std::int64_t base_;
};

}  // namespace flexteach::bench

extern "C" {
void* malloc(std::size_t size) noexcept {
  void* p = __libc_malloc(size);
  flexteach::bench::noteAlloc(p);
  return p;
}
void* calloc(std::size_t count, std::size_t size) noexcept {
  void* p = __libc_calloc(count, size);
  flexteach::bench::noteAlloc(p);
  return p;
}
void* realloc(void* ptr, std::size_t size) noexcept {
  flexteach::bench::noteFree(ptr);
  void* p = __libc_realloc(ptr, size);
  if (p == nullptr && size != 0) {
    flexteach::bench::noteAlloc(ptr);  // failed: the old block is still there
    return p;
  }
  flexteach::bench::noteAlloc(p);
  return p;
}
void free(void* ptr) noexcept {
  flexteach::bench::noteFree(ptr);
  __libc_free(ptr);
}
void* memalign(std::size_t alignment, std::size_t size) noexcept {
  void* p = __libc_memalign(alignment, size);
  flexteach::bench::noteAlloc(p);
  return p;
}
void* aligned_alloc(std::size_t alignment, std::size_t size) noexcept {
  void* p = __libc_memalign(alignment, size);
  flexteach::bench::noteAlloc(p);
  return p;
}
int posix_memalign(void** out, std::size_t alignment, std::size_t size) noexcept {
  void* p = __libc_memalign(alignment, size);
  if (p == nullptr) return 12;  // ENOMEM
  flexteach::bench::noteAlloc(p);
  *out = p;
  return 0;
}
}
