// Internal invariants: a bug stops loudly in debug and sanitizer builds and comes back as
// kInternal (never an abort or exception) in release builds.
#include "flexteach/common/demand.hpp"

#include <gtest/gtest.h>

namespace flexteach {
namespace {

Result<int> unreachable() { return FLEXTEACH_BUG("a path only a bug reaches"); }

int demandPositive(int x) {
  FLEXTEACH_DEMAND(x > 0, "x must be positive here");
  return x;
}

#ifndef NDEBUG
TEST(Demand, ABrokenInvariantAbortsWithItsMessageAndPlace) {
  GTEST_FLAG_SET(death_test_style, "threadsafe");
  EXPECT_DEATH(demandPositive(-1),
               "FlexTeach bug: x must be positive here \\(x > 0\\) at .*demand_test.cpp");
  EXPECT_DEATH((void)unreachable(), "FlexTeach bug: a path only a bug reaches");
  EXPECT_EQ(demandPositive(3), 3);
}
#else
TEST(Demand, InReleaseABugIsAnInternalErrorNotAnAbort) {
  EXPECT_EQ(demandPositive(-1), -1);  // not evaluated
  auto r = unreachable();
  ASSERT_FALSE(r);
  EXPECT_EQ(r.error().code, ErrorCode::kInternal);
  EXPECT_EQ(r.error().message, "internal error (please report): a path only a bug reaches");
}
#endif

}  // namespace
}  // namespace flexteach
