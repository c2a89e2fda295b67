#include "flexteach/common/error.hpp"

namespace flexteach {

Error Error::under(std::string_view root) const {
  if (field.empty() || root.empty()) return *this;
  Error out = *this;
  out.field = std::string(root) + "." + field;
  // The message names the field from its own section ("drive.K_L must be …"); a message that
  // starts elsewhere ("--set drive.K_L: …") keeps its text, the field still says where.
  const std::string_view head = std::string_view(field).substr(0, field.find_first_of(".["));
  const std::string_view text = message;
  const bool names_head = text.substr(0, head.size()) == head &&
                          (text.size() == head.size() || text[head.size()] == '.' ||
                           text[head.size()] == '[' || text[head.size()] == ' ');
  if (names_head) {
    out.message = std::string(root) + "." + message;
  }
  return out;
}

}  // namespace flexteach
