#pragma once
// Error and Result types of the core's public API. Exceptions never cross it: every fallible
// operation returns Result<T> = tl::expected<T, Error>.

#include <string>
#include <string_view>
#include <utility>

#include <tl/expected.hpp>

namespace flexteach {

enum class ErrorCode {
  kInvalidArgument,  // a parameter is out of its allowed range (message names field and range)
  kInfeasible,       // limits or timing that cannot be met together
  kUnstable,         // a model with a pole in the closed right half plane
  kNotConverged,     // an iterative method stopped before its tolerance
  kParse,            // a malformed file or string
  kIo,               // a file could not be read or written
  kVersion,          // a file or database newer than this program
  kCorrupt,          // stored data failed its checksum or integrity check
  kUnsupported,      // a valid request that this build cannot serve
  kCancelled,        // stopped at the caller's request
  kInternal,         // a bug: please report
};

struct Error {
  ErrorCode code = ErrorCode::kInternal;
  std::string message;

  // Returns a copy whose message is prefixed with "context: ".
  [[nodiscard]] Error withContext(std::string_view context) const {
    return Error{code, std::string(context) + ": " + message};
  }
};

template <typename T>
using Result = tl::expected<T, Error>;

// Shorthand for returning an error: `return fail(ErrorCode::kParse, "...")`.
inline tl::unexpected<Error> fail(ErrorCode code, std::string message) {
  return tl::unexpected<Error>(Error{code, std::move(message)});
}
inline tl::unexpected<Error> fail(Error error) { return tl::unexpected<Error>(std::move(error)); }

// Name of an error code for reports ("invalid_argument", ...).
std::string_view errorCodeName(ErrorCode code);

}  // namespace flexteach
