#pragma once
// FNV-1a, 64 bit (Fowler–Noll–Vo; offset basis 14695981039346656037, prime 1099511628211): the
// checksum of the experiment log's series and imported files and the project hash. Fast and
// byte-order independent; not a cryptographic hash (it detects damage, not tampering).

#include <cstdint>
#include <span>
#include <string_view>

namespace flexteach::common {

inline constexpr std::uint64_t kFnvOffset = 14695981039346656037ULL;

// The hash of `bytes`, continuing from `h` (start with kFnvOffset; pass the result on to hash
// several pieces as one).
std::uint64_t fnv1a64(std::span<const unsigned char> bytes, std::uint64_t h = kFnvOffset);
std::uint64_t fnv1a64(std::string_view text, std::uint64_t h = kFnvOffset);

}  // namespace flexteach::common
