#pragma once
// Process-wide tuning the front ends (flexteach-cli, the GUI) call once at start-up.
//
// Why: a run's series are large blocks (8 B per sample each, ~25 series per runBelt). glibc
// serves blocks above its mmap threshold (128 KiB at first) with fresh mmap'd pages and unmaps
// them on free, so every run faults its memory in again, and on the VMs FlexTeach is measured
// on a fresh 4 KiB page costs ~15 µs (bench/README.md: the planner alone went from ~2.5 to
// 125 ns per sample). With a 32 MiB mmap threshold and trimming effectively off, freed series
// stay in the heap and the next run (the GUI reruns on every edit) reuses them warm. The cost is
// that the process keeps its high-water heap until it exits, which for a desktop tool that
// reruns the same-sized computation is what we want.
#ifdef __GLIBC__
#include <malloc.h>
#endif

namespace flexteach {

inline constexpr int kMmapThresholdBytes = 32 * 1024 * 1024;  // glibc's maximum is 32 MiB
inline constexpr int kTrimThresholdBytes = 1 << 30;           // 1 GiB: trim only when huge

// Returns false when the C library refused (or is not glibc: nothing to tune there).
inline bool tuneHeapForLargeSeries() {
#ifdef __GLIBC__
  // Setting either parameter also disables glibc's dynamic threshold adjustment.
  const bool mmap_ok = mallopt(M_MMAP_THRESHOLD, kMmapThresholdBytes) == 1;
  const bool trim_ok = mallopt(M_TRIM_THRESHOLD, kTrimThresholdBytes) == 1;
  return mmap_ok && trim_ok;
#else
  return false;
#endif
}

}  // namespace flexteach
