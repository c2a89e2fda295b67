#pragma once
// Field splitting and number parsing shared by the measured-log readers (log_import.cpp and
// twincat_scope.cpp), and the Scope export as a LogTable; internal to the io area.
#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

#include "flexteach/common/error.hpp"
#include "flexteach/io/log_import.hpp"
#include "flexteach/io/twincat_scope.hpp"

namespace flexteach::io::detail {

struct Field {
  std::string_view text;
  std::size_t column = 0;  // 1-based byte position in the line
};

// kParse error "line L, column C: what" (no column when column == 0).
Error parseError(std::size_t line, std::size_t column, const std::string& what);
std::string_view trim(std::string_view s, std::size_t* lead = nullptr);
// Fields split at d (quotes respected, blanks trimmed, a trailing empty field dropped); d == ' '
// splits at runs of blanks.
std::vector<Field> splitFields(std::string_view line, char d);
// A plain decimal number ('+' allowed); decimal_comma reads ',' as the decimal mark.
bool parseNumber(std::string_view s, bool decimal_comma, double& value);
bool equalsNoCase(std::string_view a, std::string_view b);
// Incremental check for binary content (log_import.hpp, "Encoding"), shared by parseLog (the
// whole text at once) and readLog (chunk by chunk, so that it stops at the first binary byte).
class BinaryScan {
 public:
  explicit BinaryScan(std::size_t max_trailing_nul) : max_trailing_nul_(max_trailing_nul) {}
  // The next bytes of the file. Errors (kParse): the first binary byte, by line, column and
  // byte offset; a NUL run longer than max_trailing_nul is refused as soon as it is.
  Result<void> feed(std::string_view chunk);
  // After the last chunk: the length of the NUL run at the end (0: none).
  [[nodiscard]] std::size_t trailingNuls() const { return nul_run_; }

 private:
  struct Place {
    std::size_t offset = 0, line = 1, column = 1;
  };
  [[nodiscard]] Error binary(const Place& at, const std::string& what,
                             const std::string& why) const;
  std::size_t max_trailing_nul_;
  Place here_{};
  Place first_nul_{};
  std::size_t nul_run_ = 0;
};

// The Scope export into t (format, dialect, lines, metadata, columns): per time base a time
// column [ms], then its channels; moves the channels' data out of x.
void twinCatTable(LogTable& t, ScopeExport& x);

}  // namespace flexteach::io::detail
