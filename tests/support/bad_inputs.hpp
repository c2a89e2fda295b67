// Generated bad inputs for the project-file acceptance tests (issue 18): every numeric field of
// an example project × a list of bad values, as JSON text, with the field's JSON path in the
// format the errors use ("drive.K_L", "axes[1].drive.K_L", "axes[1].load_inertia_table.J_L[2]").
// Shared by the reader's exhaustive test (tests/core/io) and the CLI's sampled one (tests/app).
#pragma once

#include <array>
#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

namespace flexteach::test {

struct NumericField {
  nlohmann::json::json_pointer pointer;  // where the number is
  std::string path;                      // its JSON path as the errors name it
  std::string key;                       // the object key ("" for an array element)
};

enum class BadValue {
  kNaN,
  kPosInf,
  kNegInf,
  kOverflow,
  kHuge,
  kNegHuge,
  kZero,
  kMinusOne,
  kTiny,
  kString,
  kNull,
  kArray,
  kObject,
  kBool,
  kMissing,
  kDuplicate,
};
inline constexpr std::array<BadValue, 16> kAllBadValues = {
    BadValue::kNaN,    BadValue::kPosInf,  BadValue::kNegInf,  BadValue::kOverflow,
    BadValue::kHuge,   BadValue::kNegHuge, BadValue::kZero,    BadValue::kMinusOne,
    BadValue::kTiny,   BadValue::kString,  BadValue::kNull,    BadValue::kArray,
    BadValue::kObject, BadValue::kBool,    BadValue::kMissing, BadValue::kDuplicate};

inline std::string_view badValueName(BadValue v) {
  static constexpr std::array<std::string_view, 16> kNames = {
      "NaN",    "Infinity", "-Infinity", "1e400", "1e308",  "-1e308", "0",       "-1",
      "1e-300", "string",   "null",      "array", "object", "bool",   "missing", "duplicate"};
  return kNames[static_cast<std::size_t>(v)];
}

// Values a number field can never take: the reader must refuse them (naming the field).
inline bool alwaysRefused(BadValue v) {
  switch (v) {
    case BadValue::kNaN:
    case BadValue::kPosInf:
    case BadValue::kNegInf:
    case BadValue::kOverflow:
    case BadValue::kString:
    case BadValue::kArray:
    case BadValue::kObject:
    case BadValue::kBool:
    case BadValue::kDuplicate:
      return true;
    default:
      return false;
  }
}

namespace detail {
inline void collectNumbers(const nlohmann::json& j, const nlohmann::json::json_pointer& ptr,
                           const std::string& path, const std::string& key,
                           std::vector<NumericField>& out) {
  if (j.is_number()) {
    out.push_back({ptr, path, key});
  } else if (j.is_object()) {
    for (auto it = j.begin(); it != j.end(); ++it) {
      collectNumbers(*it, ptr / it.key(), path.empty() ? it.key() : path + "." + it.key(), it.key(),
                     out);
    }
  } else if (j.is_array()) {
    for (std::size_t i = 0; i < j.size(); ++i) {
      collectNumbers(j[i], ptr / i, path + "[" + std::to_string(i) + "]", "", out);
    }
  }
}
}  // namespace detail

// Every number of the document (the "version" too), in document order.
inline std::vector<NumericField> numericFields(const nlohmann::json& doc) {
  std::vector<NumericField> out;
  detail::collectNumbers(doc, nlohmann::json::json_pointer(), "", "", out);
  return out;
}

// The document with `field` set to `value`, as text; nullopt where the value does not apply
// (a duplicate or missing array element).
inline std::optional<std::string> mutate(const nlohmann::json& doc, const NumericField& field,
                                         BadValue value) {
  nlohmann::json j = doc;
  const nlohmann::json original = j.at(field.pointer);
  if (value == BadValue::kMissing || value == BadValue::kDuplicate) {
    if (field.key.empty()) return std::nullopt;
  }
  if (value == BadValue::kMissing) {
    j.at(field.pointer.parent_pointer()).erase(field.key);
    return j.dump(2);
  }
  static const std::string kMarker = "@@flexteach-bad-value@@";
  j.at(field.pointer) = kMarker;
  std::string text = j.dump(2);
  std::string raw;
  switch (value) {
    case BadValue::kString:
      raw = "\"12\"";
      break;
    case BadValue::kArray:
      raw = "[1]";
      break;
    case BadValue::kObject:
      raw = "{\"value\": 1}";
      break;
    case BadValue::kBool:
      raw = "true";
      break;
    case BadValue::kDuplicate:
      raw = original.dump() + ", \"" + field.key + "\": " + original.dump();
      break;
    default:
      raw = std::string(badValueName(value));
  }
  const std::string quoted = "\"" + kMarker + "\"";
  text.replace(text.find(quoted), quoted.size(), raw);
  return text;
}

}  // namespace flexteach::test
