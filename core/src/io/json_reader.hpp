#pragma once
// Internal helper of the project parser: reads the keys of one JSON object, remembers which were
// read, and reports unknown keys and wrong types with their JSON path.

#include <optional>
#include <set>
#include <string>

#include <nlohmann/json.hpp>

#include "flexteach/common/error.hpp"

namespace flexteach::io::detail {

class ObjectReader {
 public:
  // `path` is the JSON path of the object ("" for the root, "drive", "motion.moves[2]").
  ObjectReader(const nlohmann::json& object, std::string path);
  static Result<ObjectReader> make(const nlohmann::json& value, std::string path);

  Result<void> number(const char* key, double& out);  // optional: `out` keeps its default
  Result<void> optionalNumber(const char* key, std::optional<double>& out);  // null allowed
  Result<void> integer(const char* key, int& out);
  Result<void> string(const char* key, std::string& out);
  // The child value (marked as read), or nullptr when absent or null.
  const nlohmann::json* child(const char* key);
  bool has(const char* key) const;
  // kParse naming the first key that was not read.
  Result<void> finish() const;
  [[nodiscard]] std::string pathOf(const std::string& key) const;

 private:
  const nlohmann::json& object_;
  std::string path_;
  std::set<std::string> read_;
};

}  // namespace flexteach::io::detail
