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
#include <unistd.h>

#include <cstdlib>
#include <fstream>
#include <string>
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

// Restarts the process once (execv of /proc/self/exe with the same arguments) with glibc's
// transparent-huge-page tunable, GLIBC_TUNABLES=glibc.malloc.hugetlb=1, when the kernel offers
// huge pages on request (/sys/kernel/mm/transparent_hugepage/enabled is [madvise] or [always]).
// Why: glibc's tunables are read at start-up only, and with this one malloc asks the kernel for
// 2 MiB pages (madvise(MADV_HUGEPAGE) on its heap and its mmapped blocks), so a one-shot run
// that stores its series faults once per 2 MiB instead of once per 4 KiB page: bench/README.md,
// `flexteach-cli belt` on 1e6 samples with --csv: 45,700 minor faults → 1,200. Returns (and the
// process goes on as it is) when glibc is not the C library, under a sanitizer (it replaces
// malloc), when the tunable is already set, when FLEXTEACH_HUGE_PAGES is set (1 after the restart;
// 0 to opt out), or when execv fails. Call it first in main(), before anything else runs.
inline void restartWithHugePages(char** argv) {
#if defined(__GLIBC__) && !defined(__SANITIZE_ADDRESS__) && !defined(__SANITIZE_THREAD__)
  if (std::getenv("FLEXTEACH_HUGE_PAGES") != nullptr) return;
  const char* tunables = std::getenv("GLIBC_TUNABLES");
  const bool had_tunables = tunables != nullptr;
  const std::string old_tunables = had_tunables ? tunables : "";
  std::string value = old_tunables;
  if (value.find("glibc.malloc.hugetlb") != std::string::npos) return;
  std::ifstream thp("/sys/kernel/mm/transparent_hugepage/enabled");
  std::string modes;
  std::getline(thp, modes);
  if (modes.find("[madvise]") == std::string::npos && modes.find("[always]") == std::string::npos) {
    return;
  }
  value += std::string(value.empty() ? "" : ":") + "glibc.malloc.hugetlb=1";
  if (setenv("GLIBC_TUNABLES", value.c_str(), 1) != 0) return;
  setenv("FLEXTEACH_HUGE_PAGES", "1", 1);
  execv("/proc/self/exe", argv);
  // execv failed: go on without, and leave the environment as it was.
  if (had_tunables) {
    setenv("GLIBC_TUNABLES", old_tunables.c_str(), 1);
  } else {
    unsetenv("GLIBC_TUNABLES");
  }
  unsetenv("FLEXTEACH_HUGE_PAGES");
#else
  (void)argv;
#endif
}

}  // namespace flexteach
