#include "json_reader.hpp"

#include <cstdint>
#include <nlohmann/json.hpp>

namespace flexteach::io::detail {

std::string describeJson(const nlohmann::json& value) {
  if (value.is_structured()) {
    return std::string(value.is_array() ? "an array" : "an object");
  }
  std::string text = value.dump();
  if (text.size() > 40) text = text.substr(0, 37) + "...";
  if (value.is_string()) return "the string " + text;
  if (value.is_boolean()) return "the boolean " + text;
  return text;  // a number or null
}

ObjectReader::ObjectReader(const nlohmann::json& object, std::string path)
    : object_(object), path_(std::move(path)) {}

Result<ObjectReader> ObjectReader::make(const nlohmann::json& value, std::string path) {
  if (!value.is_object()) {
    return failAt(ErrorCode::kParse, path,
                  (path.empty() ? std::string("the project") : path) +
                      " must be a JSON object, got " + describeJson(value));
  }
  return ObjectReader(value, std::move(path));
}

std::string ObjectReader::pathOf(const std::string& key) const {
  return path_.empty() ? key : path_ + "." + key;
}

bool ObjectReader::has(const char* key) const { return object_.contains(key); }

const nlohmann::json* ObjectReader::nullableChild(const char* key) {
  read_.insert(key);
  auto it = object_.find(key);
  if (it == object_.end() || it->is_null()) return nullptr;
  return &*it;
}

Result<const nlohmann::json*> ObjectReader::child(const char* key) {
  read_.insert(key);
  auto it = object_.find(key);
  if (it == object_.end()) return nullptr;
  if (it->is_null()) {
    return failAt(ErrorCode::kParse, pathOf(key),
                  pathOf(key) + " must not be null (leave the key out for the default)");
  }
  return &*it;
}

Result<void> ObjectReader::number(const char* key, double& out) {
  auto v = child(key);
  if (!v) return fail(v.error());
  if (!*v) return {};
  if (!(*v)->is_number()) {
    return failAt(ErrorCode::kParse, pathOf(key),
                  pathOf(key) + " must be a number, got " + describeJson(**v));
  }
  out = (*v)->get<double>();
  return {};
}

Result<void> ObjectReader::optionalNumber(const char* key, std::optional<double>& out) {
  const nlohmann::json* v = nullableChild(key);
  if (!v) {
    out.reset();
    return {};
  }
  if (!v->is_number()) {
    return failAt(ErrorCode::kParse, pathOf(key),
                  pathOf(key) + " must be a number or null, got " + describeJson(*v));
  }
  out = v->get<double>();
  return {};
}

Result<void> ObjectReader::integer(const char* key, int& out, int lo, int hi) {
  auto v = child(key);
  if (!v) return fail(v.error());
  if (!*v) return {};
  const nlohmann::json& j = **v;
  auto refuse = [&] {
    return failAt(ErrorCode::kParse, pathOf(key),
                  pathOf(key) + " must be an integer in [" + std::to_string(lo) + ", " +
                      std::to_string(hi) + "], got " + describeJson(j));
  };
  if (!j.is_number_integer()) return refuse();
  // Compared in 64 bits: get<int>() would wrap 4294967316 to 20.
  std::int64_t x = 0;
  if (j.is_number_unsigned()) {
    const std::uint64_t u = j.get<std::uint64_t>();
    if (hi < 0 || u > static_cast<std::uint64_t>(hi)) return refuse();
    x = static_cast<std::int64_t>(u);
  } else {
    x = j.get<std::int64_t>();
  }
  if (x < lo || x > hi) return refuse();
  out = static_cast<int>(x);
  return {};
}

Result<void> ObjectReader::string(const char* key, std::string& out) {
  auto v = child(key);
  if (!v) return fail(v.error());
  if (!*v) return {};
  if (!(*v)->is_string()) {
    return failAt(ErrorCode::kParse, pathOf(key),
                  pathOf(key) + " must be a string, got " + describeJson(**v));
  }
  out = (*v)->get<std::string>();
  return {};
}

Result<void> ObjectReader::finish() const {
  for (auto it = object_.begin(); it != object_.end(); ++it) {
    if (!read_.count(it.key())) {
      return failAt(ErrorCode::kParse, pathOf(it.key()),
                    "unknown key " + pathOf(it.key()) +
                        " (check the spelling; unknown keys are not ignored)");
    }
  }
  return {};
}

}  // namespace flexteach::io::detail
