// The strict JSON parse of project files: nlohmann's SAX parser with a handler that builds the
// document, tracks the JSON path of the value being read, and refuses duplicate keys and deep
// nesting (the DOM parser keeps the last of two equal keys and recurses without a bound).
#include <algorithm>
#include <cstdint>
#include <nlohmann/json.hpp>
#include <set>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "json_reader.hpp"

namespace flexteach::io::detail {

namespace {

using nlohmann::json;

class StrictSaxHandler {
 public:
  bool null() { return put(json(nullptr)); }
  bool boolean(bool v) { return put(json(v)); }
  bool number_integer(json::number_integer_t v) { return put(json(v)); }
  bool number_unsigned(json::number_unsigned_t v) { return put(json(v)); }
  bool number_float(json::number_float_t v, const json::string_t& /*raw*/) { return put(json(v)); }
  bool string(json::string_t& v) { return put(json(std::move(v))); }
  bool binary(json::binary_t& /*v*/) {
    error_ = "binary values are not JSON text";
    return false;
  }
  bool start_object(std::size_t /*elements*/) { return open(json::object()); }
  bool start_array(std::size_t /*elements*/) { return open(json::array()); }
  bool end_object() { return close(); }
  bool end_array() { return close(); }
  bool key(json::string_t& k) {
    Frame& f = frames_.back();
    if (!f.keys.insert(k).second) {
      field_ = join(f.path, k);
      error_ = "duplicate key " + field_ +
               " (each key may appear once in an object; JSON readers disagree on which one "
               "counts)";
      return false;
    }
    f.key = k;
    return true;
  }
  bool parse_error(std::size_t position, const std::string& last_token,
                   const nlohmann::detail::exception& ex) {
    position_ = position;
    // The token as read ("\"K_L\":-Inf"): its last value part, without a sign.
    std::string_view t(last_token);
    if (const auto cut = t.find_last_of(":,[ \t\r\n"); cut != std::string_view::npos) {
      t.remove_prefix(cut + 1);
    }
    if (!t.empty() && t.front() == '-') t.remove_prefix(1);
    non_finite_ = !t.empty() && (t[0] == 'N' || t[0] == 'I' || t[0] == 'n' || t[0] == 'i');
    const std::string what = ex.what();
    // "[json.exception.parse_error.101] parse error at line 1, column 5: syntax error …"
    const auto bracket = what.find("] ");
    message_ = bracket == std::string::npos ? what : what.substr(bracket + 2);
    syntax_ = true;
    return false;
  }

  [[nodiscard]] json takeRoot() { return std::move(root_); }
  [[nodiscard]] bool syntaxError() const { return syntax_; }
  [[nodiscard]] bool nonFiniteLiteral() const { return non_finite_; }
  [[nodiscard]] std::size_t position() const { return position_; }
  [[nodiscard]] const std::string& message() const { return message_; }
  [[nodiscard]] const std::string& error() const { return error_; }
  [[nodiscard]] const std::string& errorField() const { return field_; }  // of error()
  // The JSON path of the value being read ("" at the root).
  [[nodiscard]] std::string currentPath() const {
    if (frames_.empty()) return "";
    const Frame& f = frames_.back();
    if (f.value->is_array()) return f.path + "[" + std::to_string(f.value->size()) + "]";
    return join(f.path, f.key);
  }

 private:
  struct Frame {
    json* value = nullptr;
    std::string path;
    std::string key;  // objects: the key of the value being read
    std::set<std::string> keys;
  };

  static std::string join(const std::string& path, const std::string& key) {
    return path.empty() ? key : path + "." + key;
  }

  // Stores `v` where the parser is and returns where it went (the frames hold pointers to open
  // containers only: an object's std::map and an array's last element do not move meanwhile).
  json* store(json v) {
    if (frames_.empty()) {
      root_ = std::move(v);
      return &root_;
    }
    Frame& f = frames_.back();
    if (f.value->is_array()) {
      f.value->push_back(std::move(v));
      return &f.value->back();
    }
    json& slot = (*f.value)[f.key];
    slot = std::move(v);
    return &slot;
  }
  bool put(json v) {
    store(std::move(v));
    return true;
  }
  bool open(json container) {
    std::string path = currentPath();
    if (frames_.size() >= static_cast<std::size_t>(kMaxJsonDepth)) {
      field_ = path;
      error_ = (path.empty() ? std::string("the document") : path) + " nests deeper than " +
               std::to_string(kMaxJsonDepth) + " levels";
      return false;
    }
    json* slot = store(std::move(container));
    frames_.push_back(Frame{slot, std::move(path), {}, {}});
    return true;
  }
  bool close() {
    frames_.pop_back();
    return true;
  }

  json root_;
  std::vector<Frame> frames_;
  std::string error_;    // a refusal of the handler (duplicate key, depth)
  std::string field_;    // the JSON path error_ is about
  std::string message_;  // nlohmann's parse error without its prefix
  std::size_t position_ = 0;
  bool syntax_ = false;
  bool non_finite_ = false;  // the bad token looks like NaN or Infinity
};

// "line 3, column 7" of byte offset `position` (1-based, as editors count).
std::string lineColumn(std::string_view text, std::size_t position) {
  const std::size_t end = std::min(position == 0 ? 0 : position - 1, text.size());
  std::size_t line = 1, column = 1;
  for (std::size_t i = 0; i < end; ++i) {
    if (text[i] == '\n') {
      ++line;
      column = 1;
    } else {
      ++column;
    }
  }
  return "line " + std::to_string(line) + ", column " + std::to_string(column);
}

// UTF-16/32 text (a byte order mark or NUL bytes among the first characters).
bool looksWide(std::string_view text) {
  auto starts = [&](std::string_view bom) { return text.substr(0, bom.size()) == bom; };
  if (starts("\xFF\xFE") || starts("\xFE\xFF")) return true;
  return text.substr(0, 4).find('\0') != std::string_view::npos;
}

}  // namespace

Result<json> parseStrictJson(std::string_view text) {
  if (looksWide(text)) {
    return fail(ErrorCode::kParse,
                "the file is UTF-16 or UTF-32 text (a byte order mark FF FE / FE FF or NUL "
                "bytes); save it as UTF-8");
  }
  StrictSaxHandler handler;
  bool ok = false;
  try {
    ok = json::sax_parse(text.begin(), text.end(), &handler);
  } catch (const json::exception& e) {
    return fail(ErrorCode::kParse, std::string("malformed JSON: ") + e.what());
  }
  if (ok) return handler.takeRoot();
  if (!handler.syntaxError())
    return failAt(ErrorCode::kParse, handler.errorField(), handler.error());
  const std::string path = handler.currentPath();
  const std::string where = path.empty() ? std::string() : " in " + path;
  if (handler.message().find("number overflow") != std::string::npos) {
    return failAt(ErrorCode::kParse, path,
                  (path.empty() ? std::string("a number") : path) + " at " +
                      lineColumn(text, handler.position()) +
                      " is beyond the range of a double (|x| <= 1.8e308): " + handler.message());
  }
  return failAt(ErrorCode::kParse, path,
                "malformed JSON" + where + ": " + handler.message() +
                    (handler.nonFiniteLiteral() ? " (NaN and Infinity are not JSON numbers)" : ""));
}

}  // namespace flexteach::io::detail
