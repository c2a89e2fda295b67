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
  // JSON path of the project field the error is about, as the project file spells it
  // ("drive.K_L", "axes[1].motion.v_max", "load_inertia_table.J_L[2]"); empty when the error is
  // not about one field (a numerical failure, a file that cannot be read). The UI marks this
  // field; the message names it too, for a reader.
  std::string field = {};

  // Returns a copy whose message is prefixed with "context: " (the field is kept).
  [[nodiscard]] Error withContext(std::string_view context) const {
    return Error{code, std::string(context) + ": " + message, field};
  }
  // Returns the error as seen from an enclosing object at JSON path `root`: field "drive.K_L"
  // under "axes[1]" becomes "axes[1].drive.K_L", and a message that starts with the field's
  // first path element ("drive.K_L must be > 0 …") is prefixed the same way. An error without
  // a field is returned unchanged.
  [[nodiscard]] Error under(std::string_view root) const;
};

template <typename T>
using Result = tl::expected<T, Error>;

// Shorthand for returning an error: `return fail(ErrorCode::kParse, "...")`.
inline tl::unexpected<Error> fail(ErrorCode code, std::string message) {
  return tl::unexpected<Error>(Error{code, std::move(message)});
}
inline tl::unexpected<Error> fail(Error error) { return tl::unexpected<Error>(std::move(error)); }
// An error about the project field at JSON path `field` (see Error::field):
// `return failAt(ErrorCode::kInvalidArgument, "motion.T", "motion.T must be …")`.
inline tl::unexpected<Error> failAt(ErrorCode code, std::string field, std::string message) {
  return tl::unexpected<Error>(Error{code, std::move(message), std::move(field)});
}

// Name of an error code for reports ("invalid_argument", ...).
std::string_view errorCodeName(ErrorCode code);

}  // namespace flexteach
