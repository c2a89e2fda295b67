#include "flexteach/io/log_import.hpp"

#include <algorithm>
#include <array>
#include <charconv>
#include <optional>
#include <tuple>

#include "log_text.hpp"

namespace flexteach::io {

namespace detail {

Error parseError(std::size_t line, std::size_t column, const std::string& what) {
  const std::string col = column > 0 ? ", column " + std::to_string(column) : "";
  return Error{ErrorCode::kParse, "line " + std::to_string(line) + col + ": " + what};
}

std::string_view trim(std::string_view s, std::size_t* lead) {
  const auto blank = [](char c) { return c == ' ' || c == '\t'; };
  std::size_t a = 0, b = s.size();
  while (a < b && blank(s[a])) ++a;
  while (b > a && blank(s[b - 1])) --b;
  if (lead != nullptr) *lead = a;
  return s.substr(a, b - a);
}

bool equalsNoCase(std::string_view a, std::string_view b) {
  return a.size() == b.size() && std::equal(a.begin(), a.end(), b.begin(), [](char x, char y) {
           return std::tolower(static_cast<unsigned char>(x)) ==
                  std::tolower(static_cast<unsigned char>(y));
         });
}

}  // namespace detail

namespace {

constexpr std::size_t kDetectLines = 4000;  // lines examined to choose delimiter and decimal
constexpr std::array<char, 4> kDelimiters = {'\t', ';', ',', ' '};

using detail::equalsNoCase;
using detail::Field;
using detail::parseError;
using detail::parseNumber;
using detail::splitFields;
using detail::trim;

// ---- encoding ---------------------------------------------------------------------------
bool validUtf8(std::string_view s) {
  for (std::size_t i = 0; i < s.size();) {
    const auto c = static_cast<unsigned char>(s[i]);
    std::size_t n = c < 0x80 ? 1 : (c >> 5) == 6 ? 2 : (c >> 4) == 14 ? 3 : (c >> 3) == 30 ? 4 : 0;
    if (n == 0 || i + n > s.size() || (n == 2 && c < 0xc2)) return false;
    for (std::size_t k = 1; k < n; ++k) {
      if ((static_cast<unsigned char>(s[i + k]) >> 6) != 2) return false;
    }
    i += n;
  }
  return true;
}

void appendUtf8(std::string& out, unsigned cp) {  // cp < 0x10000
  if (cp < 0x80) return out.push_back(static_cast<char>(cp));
  if (cp >= 0x800) out += static_cast<char>(0xe0 | (cp >> 12));
  out += static_cast<char>(cp < 0x800 ? (0xc0 | (cp >> 6)) : (0x80 | ((cp >> 6) & 0x3f)));
  out += static_cast<char>(0x80 | (cp & 0x3f));
}

std::string cp1252ToUtf8(std::string_view s) {
  static constexpr std::array<unsigned, 32> k80 = {
      0x20ac, 0x81,   0x201a, 0x192,  0x201e, 0x2026, 0x2020, 0x2021, 0x2c6,  0x2030, 0x160,
      0x2039, 0x152,  0x8d,   0x17d,  0x8f,   0x90,   0x2018, 0x2019, 0x201c, 0x201d, 0x2022,
      0x2013, 0x2014, 0x2dc,  0x2122, 0x161,  0x203a, 0x153,  0x9d,   0x17e,  0x178};
  std::string out;
  out.reserve(s.size() + s.size() / 8);
  for (char ch : s) {
    const auto c = static_cast<unsigned char>(ch);
    appendUtf8(out, (c >= 0x80 && c < 0xa0) ? k80[c - 0x80] : c);
  }
  return out;
}

bool isBlank(char c) { return c == ' ' || c == '\t'; }

}  // namespace

// ---- fields and numbers -------------------------------------------------------------------
std::vector<Field> detail::splitFields(std::string_view line, char d) {
  std::vector<Field> out;
  std::size_t i = 0;
  if (d == ' ') {
    while (i < line.size()) {
      while (i < line.size() && isBlank(line[i])) ++i;
      if (i >= line.size()) break;
      const std::size_t start = i;
      while (i < line.size() && !isBlank(line[i])) ++i;
      out.push_back({line.substr(start, i - start), start + 1});
    }
    return out;
  }
  while (true) {
    std::size_t end = i;
    bool quoted = false;
    while (end < line.size() && (quoted || line[end] != d)) {
      if (line[end] == '"') quoted = !quoted;
      ++end;
    }
    std::size_t lead = 0;
    std::string_view f = trim(line.substr(i, end - i), &lead);
    if (f.size() >= 2 && f.front() == '"' && f.back() == '"') f = f.substr(1, f.size() - 2);
    out.push_back({f, i + lead + 1});
    if (end >= line.size()) break;
    i = end + 1;
  }
  if (out.size() > 1 && out.back().text.empty()) out.pop_back();  // "1;2;3;" style
  return out;
}

bool detail::parseNumber(std::string_view s, bool decimal_comma, double& value) {
  if (!s.empty() && s.front() == '+') s.remove_prefix(1);
  if (s.empty()) return false;
  std::array<char, 64> buf{};
  if (s.size() >= buf.size()) return false;
  for (std::size_t i = 0; i < s.size(); ++i) {
    char c = s[i];
    if (decimal_comma) {
      if (c == '.') return false;  // '.' is then a thousands separator or garbage
      if (c == ',') c = '.';
    }
    buf[i] = c;
  }
  const auto r = std::from_chars(buf.data(), buf.data() + s.size(), value);
  return r.ec == std::errc() && r.ptr == buf.data() + s.size();
}

namespace {

// Number of fields when all are numeric; 0 for a blank line, -1 when some field is not a number.
int numericCount(std::string_view line, char d, bool dc) {
  if (trim(line).empty()) return 0;
  const auto fields = splitFields(line, d);
  double v = 0.0;
  const bool all = std::all_of(fields.begin(), fields.end(),
                               [&](const Field& f) { return parseNumber(f.text, dc, v); });
  return all ? static_cast<int>(fields.size()) : -1;
}

struct Choice {
  char delimiter = ',';
  bool decimal_comma = false;
  std::size_t start = 0;  // 0-based line index of the block's first row
  std::size_t rows = 0;   // rows in the detection window
  int fields = 0;
};

Choice detect(const std::vector<std::string_view>& lines, const LogParseOptions& o) {
  Choice best;
  const std::size_t n = std::min(lines.size(), kDetectLines);
  for (char d : kDelimiters) {
    if (o.delimiter && *o.delimiter != d) continue;
    for (bool dc : {false, true}) {
      if ((dc && d == ',') || (o.decimal_comma && *o.decimal_comma != dc)) continue;
      std::size_t run = 0, run_start = 0;
      int run_fields = 0;
      for (std::size_t i = 0; i < n; ++i) {
        const int c = numericCount(lines[i], d, dc);
        if (c == 0) continue;
        if (c >= 2 && c == run_fields) {
          ++run;
        } else {
          run = c >= 2 ? 1 : 0;
          run_start = i;
          run_fields = c >= 2 ? c : 0;
        }
        if (run > best.rows) best = {d, dc, run_start, run, run_fields};
      }
    }
  }
  return best;
}

std::string fieldCountError(std::size_t got, int expected) {
  return std::to_string(got) + " field" + (got == 1 ? "" : "s") + ", expected " +
         std::to_string(expected) + " (a ragged or truncated row)";
}

// Why row `index` (0-based) does not fit the block: field count or the first non-number.
Error rowError(std::size_t index, std::string_view line, const Choice& c) {
  const auto fields = splitFields(line, c.delimiter);
  const auto expected = static_cast<std::size_t>(c.fields);
  if (fields.size() != expected) {
    const std::size_t col = fields.size() < expected ? line.size() + 1 : fields[expected].column;
    return parseError(index + 1, col, fieldCountError(fields.size(), c.fields));
  }
  double v = 0.0;
  for (std::size_t k = 0; k < fields.size(); ++k) {
    if (!parseNumber(fields[k].text, c.decimal_comma, v)) {
      return parseError(index + 1, fields[k].column,
                        "field " + std::to_string(k + 1) + " \"" +
                            std::string(fields[k].text.substr(0, 40)) + "\" is not a number");
    }
  }
  return parseError(index + 1, 0, "unexpected row");
}

}  // namespace

std::string_view logFormatName(LogFormat format) {
  return format == LogFormat::kTwinCatScope ? "twincat-scope" : "csv";
}

std::pair<std::string, std::string> splitNameAndUnit(std::string_view header) {
  std::string_view h = trim(header);
  for (auto [open, close] : {std::pair{'[', ']'}, std::pair{'(', ')'}}) {
    if (h.size() >= 2 && h.back() == close) {
      const std::size_t p = h.rfind(open);
      if (p != std::string_view::npos) {
        return {std::string(trim(h.substr(0, p))),
                std::string(trim(h.substr(p + 1, h.size() - p - 2)))};
      }
    }
  }
  return {std::string(h), ""};
}

Result<void> LogParseOptions::validate() const {
  if (delimiter &&
      std::find(kDelimiters.begin(), kDelimiters.end(), *delimiter) == kDelimiters.end()) {
    return fail(ErrorCode::kInvalidArgument, "delimiter must be tab, ';', ',' or space");
  }
  for (auto [name, value] :
       {std::pair{"max_line_bytes", max_line_bytes}, std::pair{"max_file_bytes", max_file_bytes},
        std::pair{"max_rows", max_rows}}) {
    if (value == 0) {
      return fail(ErrorCode::kInvalidArgument, std::string(name) + " must be >= 1, got 0");
    }
  }
  return {};
}

namespace {

// The text of the file: a UTF-8 BOM, trailing NULs and a DOS end-of-file mark dropped, cp1252
// converted to UTF-8 (into `converted`, which the returned view may point into); sets
// t.encoding and the trailing_nul warning. Errors: an empty file, binary content.
Result<std::string_view> decodeText(std::string_view bytes, const LogParseOptions& options,
                                    LogTable& t, std::string& converted) {
  std::string_view body = bytes;
  t.encoding = "utf-8";
  if (body.substr(0, 3) == "\xEF\xBB\xBF") {
    body.remove_prefix(3);
    t.encoding = "utf-8-bom";
  }
  detail::BinaryScan scan(options.max_trailing_nul_bytes);
  if (auto r = scan.feed(bytes); !r) return fail(r.error());
  const std::size_t nuls = scan.trailingNuls();
  body.remove_suffix(nuls);
  if (!body.empty() && body.back() == '\x1a') body.remove_suffix(1);  // DOS end-of-file mark
  if (nuls > 0) {
    t.warnings.push_back({"trailing_nul", std::to_string(nuls) +
                                              " NUL bytes at the end dropped (a preallocated "
                                              "file cut short?)"});
  }
  if (body.find_first_not_of(" \t\r\n") == std::string_view::npos) {
    return fail(ErrorCode::kParse, "the file is empty");
  }
  converted = validUtf8(body) ? std::string() : cp1252ToUtf8(body);
  if (!converted.empty())
    std::tie(body, t.encoding) = std::pair{std::string_view(converted), "cp1252"};
  return body;
}

// Lines (\n, \r\n, or lone \r), with the length and row-count checks.
Result<std::vector<std::string_view>> splitLines(std::string_view body,
                                                 const LogParseOptions& options) {
  std::vector<std::string_view> lines;
  const char eol = body.find('\n') == std::string_view::npos ? '\r' : '\n';
  for (std::size_t start = 0; start <= body.size();) {
    std::size_t end = body.find(eol, start);
    if (end == std::string_view::npos) end = body.size();
    std::string_view line = body.substr(start, end - start);
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    const std::size_t no = lines.size() + 1;
    if (line.size() > options.max_line_bytes) {
      return fail(parseError(
          no, 0,
          "longer than " + std::to_string(options.max_line_bytes) + " bytes; not a text log?"));
    }
    // The data block starts within the detection window, so more lines mean more rows.
    if (lines.size() > kDetectLines && lines.size() - kDetectLines >= options.max_rows) {
      return fail(parseError(no, 0,
                             "more than " + std::to_string(options.max_rows) +
                                 " data rows (the import's max_rows, --max-rows)"));
    }
    lines.push_back(line);
    start = end + 1;
  }
  return lines;
}

// The data block: every non-blank line from its start on (an optional final "EOF") into
// t.columns' values, t.data_lines and the line numbers. Errors: a row that does not fit.
Result<void> readDataBlock(const std::vector<std::string_view>& lines, const Choice& c,
                           const LogParseOptions& options, LogTable& t) {
  std::size_t last = lines.size();
  while (last > c.start && trim(lines[last - 1]).empty()) --last;
  if (last > c.start + 1 && trim(lines[last - 1]) == "EOF") --last;
  for (std::size_t i = c.start; i < last; ++i) {
    if (trim(lines[i]).empty()) continue;
    const auto fields = splitFields(lines[i], c.delimiter);
    bool ok = fields.size() == t.columns.size();
    for (std::size_t k = 0; ok && k < fields.size(); ++k) {
      double v = 0.0;
      ok = parseNumber(fields[k].text, c.decimal_comma, v);
      t.columns[k].values.push_back(v);
    }
    if (!ok) return fail(rowError(i, lines[i], c));
    t.last_data_line = i + 1;
    t.data_lines.push_back(i + 1);
    if (t.data_lines.size() > options.max_rows) {
      return fail(parseError(i + 1, 0,
                             "more than " + std::to_string(options.max_rows) +
                                 " data rows (the import's max_rows, --max-rows)"));
    }
  }
  t.first_data_line = c.start + 1;
  return {};
}

// Above the block: the column names (the last row with as many fields as the block) and the
// metadata rows before it. Errors: a numeric row there (the block was interrupted).
Result<void> readAboveBlock(const std::vector<std::string_view>& lines, const Choice& c,
                            LogTable& t) {
  std::vector<std::vector<Field>> above;
  std::vector<std::size_t> above_line;
  std::optional<std::size_t> last_numeric;  // a numeric row above: the block was interrupted
  for (std::size_t i = 0; i < c.start; ++i) {
    if (trim(lines[i]).empty()) continue;
    above.push_back(splitFields(lines[i], c.delimiter));
    above_line.push_back(i + 1);
    if (numericCount(lines[i], c.delimiter, c.decimal_comma) >= 2) last_numeric = i;
  }
  if (last_numeric) {
    std::size_t bad = *last_numeric;
    if (numericCount(lines[bad], c.delimiter, c.decimal_comma) == c.fields) {
      do ++bad;
      while (trim(lines[bad]).empty());
    }
    return fail(rowError(bad, lines[bad], c)
                    .withContext("the data rows are interrupted (the longest block starts at "
                                 "line " +
                                 std::to_string(c.start + 1) + ")"));
  }
  std::size_t meta_end = above.size();
  if (!above.empty() && above.back().size() == t.columns.size()) {
    const std::size_t name_row = above.size() - 1;
    for (std::size_t k = 0; k < t.columns.size(); ++k) {
      std::tie(t.columns[k].name, t.columns[k].unit) = splitNameAndUnit(above[name_row][k].text);
    }
    t.header_line = above_line[name_row];
    meta_end = name_row;
  } else {
    t.warnings.push_back({"no_header", "no column names above the data; named by number"});
  }
  for (std::size_t k = 0; k < t.columns.size(); ++k) {
    if (t.columns[k].name.empty()) t.columns[k].name = "column " + std::to_string(k + 1);
  }
  for (std::size_t k = 0; k < meta_end; ++k) {
    std::string value;
    for (std::size_t j = 1; j < above[k].size(); ++j)
      value += (j > 1 ? " " : "") + std::string(above[k][j].text);
    t.metadata.emplace_back(std::string(above[k][0].text), value);
  }
  return {};
}

}  // namespace

// Decode, split into lines, then either a TwinCAT Scope export or a delimited table: the layout
// detected, the data block read, the header and metadata above it.
Result<LogTable> parseLog(std::string_view bytes, const LogParseOptions& options) {
  if (auto r = options.validate(); !r) return fail(r.error());
  LogTable t;
  std::string converted;  // the cp1252 text, which `body` and `lines` may point into
  auto body = decodeText(bytes, options, t, converted);
  if (!body) return fail(body.error());
  auto lines = splitLines(*body, options);
  if (!lines) return fail(lines.error());
  if (const auto sep = twinCatSeparator(*lines, options.delimiter)) {
    auto scope = parseTwinCatScope(*lines, *sep, options.decimal_comma);
    if (!scope) return fail(scope.error());
    detail::twinCatTable(t, *scope);
    return t;
  }
  const Choice c = detect(*lines, options);
  if (c.rows == 0) {
    return fail(ErrorCode::kParse,
                "no data: no rows of two or more numbers separated by tab, "
                "';', ',' or spaces");
  }
  t.delimiter = c.delimiter;
  t.decimal_comma = c.decimal_comma;
  t.columns.resize(static_cast<std::size_t>(c.fields));
  if (auto r = readDataBlock(*lines, c, options, t); !r) return fail(r.error());
  if (auto r = readAboveBlock(*lines, c, t); !r) return fail(r.error());
  return t;
}

}  // namespace flexteach::io
