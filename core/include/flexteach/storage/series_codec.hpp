#pragma once
// Byte layout of stored series: little-endian IEEE-754 float64, split into chunks of at most
// kMaxChunkBytes, with an FNV-1a 64 checksum over all bytes ("fnv1a64:<16 hex digits>").

#include <cstddef>
#include <cstdint>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "flexteach/common/error.hpp"
#include "flexteach/common/fnv1a.hpp"

namespace flexteach::storage {

inline constexpr std::size_t kMaxChunkBytes = 65536;
inline constexpr std::size_t kValuesPerChunk = kMaxChunkBytes / sizeof(double);

// Little-endian bytes of the values, bit for bit (any host byte order).
std::vector<unsigned char> encodeFloat64Le(std::span<const double> values);
// Inverse of encodeFloat64Le. Errors: kCorrupt when the size is not a multiple of 8.
Result<std::vector<double>> decodeFloat64Le(std::span<const unsigned char> bytes);

// FNV-1a 64 of the bytes, streaming: start with kFnvOffset (common/fnv1a.hpp).
using common::fnv1a64;
using common::kFnvOffset;
// "fnv1a64:" + 16 lower-case hex digits.
std::string checksumString(std::uint64_t h);

}  // namespace flexteach::storage
