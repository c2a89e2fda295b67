#pragma once
// Internal helpers of the project parser: a strict JSON parse (duplicate keys, overflowing
// numbers and deep nesting refused with their JSON path) and a reader of one JSON object's keys
// that remembers which were read and reports unknown keys, nulls and wrong types with their path.

#include <climits>
#include <optional>
#include <set>
#include <string>
#include <string_view>

#include <nlohmann/json.hpp>

#include "flexteach/common/error.hpp"

namespace flexteach::io::detail {

// Parses JSON text like nlohmann::json::parse (a UTF-8 byte order mark is skipped) but refuses a
// key that appears twice in one object, a number beyond the range of a double (1e400), nesting
// deeper than kMaxJsonDepth and UTF-16/UTF-32 text. kParse; messages name the JSON path of the
// value ("drive.K_L") and, for syntax errors, the line and column.
inline constexpr int kMaxJsonDepth = 64;
Result<nlohmann::json> parseStrictJson(std::string_view text);

// A short description of a JSON value for messages: its text when short, else its type.
std::string describeJson(const nlohmann::json& value);

class ObjectReader {
 public:
  // `path` is the JSON path of the object ("" for the root, "drive", "motion.moves[2]").
  ObjectReader(const nlohmann::json& object, std::string path);
  static Result<ObjectReader> make(const nlohmann::json& value, std::string path);

  // Absent: `out` keeps its default. Present: must be a (finite) number; null is refused.
  Result<void> number(const char* key, double& out);
  Result<void> optionalNumber(const char* key, std::optional<double>& out);  // null allowed
  // Absent: `out` keeps its default. Present: an integer in [lo, hi] (null, 2.5, 4294967297 for
  // an int are refused, the message naming the range).
  Result<void> integer(const char* key, int& out, int lo = INT_MIN, int hi = INT_MAX);
  Result<void> string(const char* key, std::string& out);  // null refused
  // The child value (marked as read); nullptr when absent; kParse when null.
  Result<const nlohmann::json*> child(const char* key);
  // The child value (marked as read), or nullptr when absent or null (keys where null means
  // "none", e.g. motion.moves).
  const nlohmann::json* nullableChild(const char* key);
  bool has(const char* key) const;
  // kParse naming the first key that was not read.
  Result<void> finish() const;
  [[nodiscard]] std::string pathOf(const std::string& key) const;
  [[nodiscard]] const std::string& path() const { return path_; }

 private:
  const nlohmann::json& object_;
  std::string path_;
  std::set<std::string> read_;
};

}  // namespace flexteach::io::detail
