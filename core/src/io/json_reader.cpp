#include "json_reader.hpp"

#include <nlohmann/json.hpp>

namespace flexteach::io::detail {

namespace {
std::string typeName(const nlohmann::json& v) { return v.type_name(); }
}  // namespace

ObjectReader::ObjectReader(const nlohmann::json& object, std::string path)
    : object_(object), path_(std::move(path)) {}

Result<ObjectReader> ObjectReader::make(const nlohmann::json& value, std::string path) {
  if (!value.is_object()) {
    return fail(ErrorCode::kParse, (path.empty() ? std::string("the project") : path) +
                                       " must be a JSON object, got " + typeName(value));
  }
  return ObjectReader(value, std::move(path));
}

std::string ObjectReader::pathOf(const std::string& key) const {
  return path_.empty() ? key : path_ + "." + key;
}

bool ObjectReader::has(const char* key) const { return object_.contains(key); }

const nlohmann::json* ObjectReader::child(const char* key) {
  read_.insert(key);
  auto it = object_.find(key);
  if (it == object_.end() || it->is_null()) return nullptr;
  return &*it;
}

Result<void> ObjectReader::number(const char* key, double& out) {
  const nlohmann::json* v = child(key);
  if (!v) return {};
  if (!v->is_number()) {
    return fail(ErrorCode::kParse, pathOf(key) + " must be a number, got " + typeName(*v));
  }
  out = v->get<double>();
  return {};
}

Result<void> ObjectReader::optionalNumber(const char* key, std::optional<double>& out) {
  const nlohmann::json* v = child(key);
  if (!v) {
    out.reset();
    return {};
  }
  if (!v->is_number()) {
    return fail(ErrorCode::kParse, pathOf(key) + " must be a number or null, got " + typeName(*v));
  }
  out = v->get<double>();
  return {};
}

Result<void> ObjectReader::integer(const char* key, int& out) {
  const nlohmann::json* v = child(key);
  if (!v) return {};
  if (!v->is_number_integer()) {
    return fail(ErrorCode::kParse, pathOf(key) + " must be an integer, got " + v->dump());
  }
  out = v->get<int>();
  return {};
}

Result<void> ObjectReader::string(const char* key, std::string& out) {
  const nlohmann::json* v = child(key);
  if (!v) return {};
  if (!v->is_string()) {
    return fail(ErrorCode::kParse, pathOf(key) + " must be a string, got " + typeName(*v));
  }
  out = v->get<std::string>();
  return {};
}

Result<void> ObjectReader::finish() const {
  for (auto it = object_.begin(); it != object_.end(); ++it) {
    if (!read_.count(it.key())) {
      return fail(ErrorCode::kParse, "unknown key " + pathOf(it.key()) +
                                         " (check the spelling; unknown keys are not ignored)");
    }
  }
  return {};
}

}  // namespace flexteach::io::detail
