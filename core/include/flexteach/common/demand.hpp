#pragma once
// Internal invariants (issue 21). A bug must stop loudly where it happens while the code is
// developed and tested, and must never abort a user's run:
//
//   FLEXTEACH_DEMAND(cond, "why")  in debug and sanitizer builds (no NDEBUG): when cond is false,
//                                  prints "FlexTeach bug: why (cond) at file:line" to stderr and
//                                  aborts. In release builds it evaluates nothing.
//   return FLEXTEACH_BUG("why");   a path that only a bug reaches, in a function returning
//                                  Result<T>: aborts like a failed DEMAND in debug builds; in
//                                  release builds returns kInternal "internal error (please
//                                  report): why", so the API still never throws or aborts.
#include <cstdio>
#include <cstdlib>
#include <string>

#include "flexteach/common/error.hpp"

namespace flexteach::detail {

[[noreturn]] inline void demandFailed(const char* what, const char* condition, const char* file,
                                      int line) {
  std::fprintf(stderr, "FlexTeach bug: %s (%s) at %s:%d\n", what, condition, file, line);
  std::fflush(stderr);
  std::abort();
}

inline tl::unexpected<Error> bug(const std::string& what, [[maybe_unused]] const char* file,
                                 [[maybe_unused]] int line) {
#ifndef NDEBUG
  demandFailed(what.c_str(), "unreachable", file, line);
#else
  return fail(ErrorCode::kInternal, "internal error (please report): " + what);
#endif
}

}  // namespace flexteach::detail

#ifndef NDEBUG
#define FLEXTEACH_DEMAND(condition, what) \
  ((condition) ? static_cast<void>(0)     \
               : ::flexteach::detail::demandFailed((what), #condition, __FILE__, __LINE__))
#else
#define FLEXTEACH_DEMAND(condition, what) static_cast<void>(0)
#endif

#define FLEXTEACH_BUG(what) ::flexteach::detail::bug((what), __FILE__, __LINE__)
