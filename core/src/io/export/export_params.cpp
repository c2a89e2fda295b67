#include "flexteach/io/export/export_params.hpp"

#include <array>
#include <cctype>
#include <cmath>
#include <numbers>
#include <string>
#include <utility>

#include "flexteach/common/validate.hpp"

namespace flexteach::io::exporting {

namespace {
constexpr std::array<std::pair<Format, std::string_view>, 9> kFormats{{
    {Format::kCsv, "csv"},
    {Format::kJson, "json"},
    {Format::kCia402, "cia402"},
    {Format::kGalil, "galil"},
    {Format::kPvt, "pvt"},
    {Format::kPmac, "pmac"},
    {Format::kLinuxCnc, "linuxcnc"},
    {Format::kCHeader, "c"},
    {Format::kMat, "mat"},
}};
constexpr std::array<std::pair<Unit, std::string_view>, 4> kUnits{
    {{Unit::kRad, "rad"}, {Unit::kDeg, "deg"}, {Unit::kMm, "mm"}, {Unit::kCounts, "counts"}}};
constexpr std::array<std::pair<PmacTimeBase, std::string_view>, 2> kPmacTimeBases{
    {{PmacTimeBase::kWholeMs, "ms"}, {PmacTimeBase::kQuarterUs, "quarter-us"}}};
constexpr std::array<std::pair<SignalKind, std::string_view>, 3> kSignals{
    {{SignalKind::kTaught, "u"}, {SignalKind::kObjective, "r"}, {SignalKind::kMotor, "motor"}}};

template <typename E, std::size_t N>
std::string_view nameOf(const std::array<std::pair<E, std::string_view>, N>& table, E value) {
  for (const auto& [e, name] : table) {
    if (e == value) return name;
  }
  return "?";
}

template <typename E, std::size_t N>
Result<E> parseOf(const std::array<std::pair<E, std::string_view>, N>& table,
                  std::string_view field, std::string_view text) {
  std::string allowed;
  for (const auto& [e, name] : table) {
    if (name == text) return e;
    allowed += (allowed.empty() ? "" : ", ") + std::string(name);
  }
  return fail(ErrorCode::kInvalidArgument, std::string(field) + " must be one of " + allowed +
                                               ", got \"" + std::string(text) + "\"");
}

bool isCIdentifier(const std::string& s) {
  static constexpr std::array<std::string_view, 12> kKeywords{
      "int",  "double", "float", "char",     "static", "const",
      "void", "long",   "short", "unsigned", "signed", "return"};
  if (s.empty() || s.size() > 63) return false;
  if (!(std::isalpha(static_cast<unsigned char>(s[0])) || s[0] == '_')) return false;
  for (char c : s) {
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_')) return false;
  }
  for (auto k : kKeywords) {
    if (s == k) return false;
  }
  return true;
}
Result<void> validateGalil(const GalilParams& g, bool required) {
  if (!g.tm_us && required) {
    return fail(ErrorCode::kInvalidArgument,
                "galil.tm_us (the servo sample time TM the program runs at, 31.25 … 20000 µs) "
                "is required: a controller at another TM (default 1000 µs) plays the move at "
                "another speed");
  }
  if (g.tm_us) {
    if (auto r = requireInRange("galil.tm_us", *g.tm_us, 31.25, 20000.0, "µs"); !r) return r;
  }
  if (g.axis < 'A' || g.axis > 'H') {
    return fail(ErrorCode::kInvalidArgument,
                std::string("galil.axis must be one of A … H, got \"") + g.axis + "\"");
  }
  if (g.max_increment < 1 || g.max_increment > kGalilMaxIncrement) {
    return fail(ErrorCode::kInvalidArgument,
                "galil.max_increment must be in [1, 32762] counts (CD n: |n| <= 32762), got " +
                    std::to_string(g.max_increment));
  }
  if (g.block < 1 || g.block > kGalilContourBuffer / 2) {
    return fail(ErrorCode::kInvalidArgument,
                "galil.block must be in [1, 255] segments, got " + std::to_string(g.block));
  }
  return {};
}

Result<void> validateCia402(const Cia402Params& c) {
  if (c.exponent < -12 || c.exponent > 0) {
    return fail(
        ErrorCode::kInvalidArgument,
        "cia402.exponent (0x60C2:02) must be in [-12, 0], got " + std::to_string(c.exponent));
  }
  for (double cycle : c.allowed_cycles) {
    if (auto r = requireInRange("cia402.allowed_cycles", cycle, 1e-7, 10.0, "s"); !r) return r;
  }
  if (c.velocity_feedforward) {
    if (auto r = requireInRange("cia402.velocity_scale", c.velocity_scale, 1e-9, 1e9, ""); !r) {
      return r;
    }
  }
  if (c.torque_feedforward) {
    if (auto r = requireInRange("cia402.rated_torque", c.rated_torque, 1e-6, 1e6, "N·m"); !r) {
      return r;
    }
  }
  return {};
}
}  // namespace

std::string_view formatName(Format format) { return nameOf(kFormats, format); }
Result<Format> parseFormat(std::string_view text) { return parseOf(kFormats, "format", text); }
std::string_view unitName(Unit unit) { return nameOf(kUnits, unit); }
Result<Unit> parseUnit(std::string_view text) { return parseOf(kUnits, "unit", text); }
std::string_view signalKindName(SignalKind kind) { return nameOf(kSignals, kind); }
Result<SignalKind> parseSignalKind(std::string_view text) {
  return parseOf(kSignals, "signal", text);
}

std::string_view pmacTimeBaseName(PmacTimeBase base) { return nameOf(kPmacTimeBases, base); }
Result<PmacTimeBase> parsePmacTimeBase(std::string_view text) {
  return parseOf(kPmacTimeBases, "pvt.pmac_time_base", text);
}

bool ExportParams::needsCounts() const {
  return format == Format::kCia402 || format == Format::kGalil;
}

double ExportParams::scale() const {
  double s = 1.0;
  switch (unit) {
    case Unit::kRad:
      s = 1.0;
      break;
    case Unit::kDeg:
      s = 180.0 / std::numbers::pi;
      break;
    case Unit::kMm:
      s = 1000.0 * pulley_radius;
      break;
    case Unit::kCounts:
      s = counts_per_rev * gear_ratio / (2.0 * std::numbers::pi);
      break;
  }
  return invert ? -s : s;
}

Result<void> ExportParams::validate() const {
  if (unit == Unit::kCounts) {
    if (auto r = requireInRange("counts_per_rev", counts_per_rev, 1.0, 1e12, "counts"); !r) {
      return r;
    }
  }
  if (auto r = requireInRange("gear_ratio", gear_ratio, 1e-6, 1e6, ""); !r) return r;
  if (unit == Unit::kMm) {
    if (auto r = requireInRange("pulley_radius", pulley_radius, 1e-6, 100.0, "m"); !r) return r;
  }
  if (cycle) {
    if (auto r = requireInRange("cycle", *cycle, 1e-7, 10.0, "s"); !r) return r;
  }
  if (needsCounts() && unit != Unit::kCounts) {
    return fail(ErrorCode::kInvalidArgument,
                std::string("format ") + std::string(formatName(format)) +
                    " writes integer encoder counts: unit must be counts (with counts_per_rev "
                    "and gear_ratio), got " +
                    std::string(unitName(unit)));
  }
  if (auto r = validateGalil(galil, format == Format::kGalil); !r) return r;
  if (auto r = validateCia402(cia402); !r) return r;
  if (auto r = requireInRange("pvt.segment_time", pvt.segment_time, 1e-6, 4.095, "s"); !r) {
    return r;
  }
  if (pvt.pmac_program < 1 || pvt.pmac_program > 32767) {
    return fail(ErrorCode::kInvalidArgument,
                "pvt.pmac_program must be in [1, 32767], got " + std::to_string(pvt.pmac_program));
  }
  if (pvt.pmac_axis < 'A' || pvt.pmac_axis > 'Z') {
    return fail(ErrorCode::kInvalidArgument,
                std::string("pvt.pmac_axis must be a letter A … Z, got \"") + pvt.pmac_axis + "\"");
  }
  if (!isCIdentifier(c_name)) {
    return fail(ErrorCode::kInvalidArgument,
                "c_name must be a C identifier ([A-Za-z_][A-Za-z0-9_]*, at most 63 characters, "
                "not a keyword), got \"" +
                    c_name + "\"");
  }
  return {};
}

}  // namespace flexteach::io::exporting
