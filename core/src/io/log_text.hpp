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
// The Scope export into t (format, dialect, lines, metadata, columns): per time base a time
// column [ms], then its channels; moves the channels' data out of x.
void twinCatTable(LogTable& t, ScopeExport& x);

}  // namespace flexteach::io::detail
