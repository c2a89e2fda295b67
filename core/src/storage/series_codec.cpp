#include "flexteach/storage/series_codec.hpp"

#include <bit>
#include <cstdio>
#include <cstring>

namespace flexteach::storage {

std::vector<unsigned char> encodeFloat64Le(std::span<const double> values) {
  std::vector<unsigned char> out(values.size() * sizeof(double));
  if constexpr (std::endian::native == std::endian::little) {
    if (!values.empty()) std::memcpy(out.data(), values.data(), out.size());
  } else {
    for (std::size_t i = 0; i < values.size(); ++i) {
      const auto bits = std::bit_cast<std::uint64_t>(values[i]);
      for (std::size_t b = 0; b < 8; ++b) {
        out[i * 8 + b] = static_cast<unsigned char>((bits >> (8 * b)) & 0xffu);
      }
    }
  }
  return out;
}

Result<std::vector<double>> decodeFloat64Le(std::span<const unsigned char> bytes) {
  if (bytes.size() % sizeof(double) != 0) {
    return fail(ErrorCode::kCorrupt, "series data of " + std::to_string(bytes.size()) +
                                         " bytes is not a whole number of float64 values");
  }
  std::vector<double> out(bytes.size() / sizeof(double));
  if constexpr (std::endian::native == std::endian::little) {
    if (!out.empty()) std::memcpy(out.data(), bytes.data(), bytes.size());
  } else {
    for (std::size_t i = 0; i < out.size(); ++i) {
      std::uint64_t bits = 0;
      for (std::size_t b = 0; b < 8; ++b) {
        bits |= static_cast<std::uint64_t>(bytes[i * 8 + b]) << (8 * b);
      }
      out[i] = std::bit_cast<double>(bits);
    }
  }
  return out;
}

std::string checksumString(std::uint64_t h) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "fnv1a64:%016llx", static_cast<unsigned long long>(h));
  return buf;
}

}  // namespace flexteach::storage
