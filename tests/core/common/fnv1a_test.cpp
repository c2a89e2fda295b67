// FNV-1a 64 against the published test vectors (Fowler, Noll, Vo: the FNV reference page's
// "test vectors" for FNV-1a 64).
#include <gtest/gtest.h>

#include "flexteach/common/fnv1a.hpp"

namespace flexteach::common {
namespace {

TEST(Fnv1a64, PublishedTestVectors) {
  EXPECT_EQ(fnv1a64(""), 0xcbf29ce484222325ULL);
  EXPECT_EQ(fnv1a64("a"), 0xaf63dc4c8601ec8cULL);
  EXPECT_EQ(fnv1a64("foobar"), 0x85944171f73967e8ULL);
}

TEST(Fnv1a64, HashingInPiecesIsHashingTheWhole) {
  EXPECT_EQ(fnv1a64("bar", fnv1a64("foo")), fnv1a64("foobar"));
}

}  // namespace
}  // namespace flexteach::common
