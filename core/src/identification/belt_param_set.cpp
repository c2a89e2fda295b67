// Names, units, access and validation of the fitted belt parameters.

#include <algorithm>
#include <array>
#include <cmath>
#include <string>

#include "fit_common.hpp"
#include "flexteach/common/demand.hpp"
#include "flexteach/common/validate.hpp"
#include "flexteach/identification/identify_belt.hpp"

namespace flexteach::identification {

namespace {

constexpr std::array<BeltParam, kBeltParamCount> kAll = {BeltParam::kJ_M, BeltParam::kJ_L,
                                                         BeltParam::kK_L, BeltParam::kD_L,
                                                         BeltParam::kKp,  BeltParam::kKv};

std::string lower(std::string_view s) {
  std::string out(s);
  std::transform(out.begin(), out.end(), out.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return out;
}

std::string allNames() {
  std::string out;
  for (BeltParam p : kAll) out += (out.empty() ? "" : ", ") + std::string(beltParamName(p));
  return out;
}

}  // namespace

std::string_view beltParamName(BeltParam p) {
  switch (p) {
    case BeltParam::kJ_M:
      return "J_M";
    case BeltParam::kJ_L:
      return "J_L";
    case BeltParam::kK_L:
      return "K_L";
    case BeltParam::kD_L:
      return "D_L";
    case BeltParam::kKp:
      return "Kp";
    case BeltParam::kKv:
      return "Kv";
  }
  return "?";
}

std::string_view beltParamUnit(BeltParam p) {
  switch (p) {
    case BeltParam::kJ_M:
    case BeltParam::kJ_L:
      return "kg·m²";
    case BeltParam::kK_L:
      return "N·m/rad";
    case BeltParam::kD_L:
    case BeltParam::kKv:
      return "N·m·s/rad";
    case BeltParam::kKp:
      return "1/s";
  }
  return "";
}

Result<BeltParam> parseBeltParam(std::string_view name) {
  for (BeltParam p : kAll) {
    if (beltParamName(p) == name) return p;
  }
  for (BeltParam p : kAll) {
    if (lower(beltParamName(p)) == lower(name)) return p;
  }
  return fail(ErrorCode::kInvalidArgument,
              "unknown belt parameter \"" + std::string(name) + "\" (known: " + allNames() + ")");
}

Result<std::vector<BeltParam>> parseBeltParamList(std::string_view list) {
  std::vector<BeltParam> out;
  std::size_t start = 0;
  while (start <= list.size()) {
    const std::size_t end = std::min(list.find(',', start), list.size());
    std::string_view item = list.substr(start, end - start);
    while (!item.empty() && item.front() == ' ') item.remove_prefix(1);
    while (!item.empty() && item.back() == ' ') item.remove_suffix(1);
    if (!item.empty()) {
      auto p = parseBeltParam(item);
      if (!p) return fail(p.error());
      if (std::find(out.begin(), out.end(), *p) != out.end()) {
        return fail(ErrorCode::kInvalidArgument,
                    "belt parameter " + std::string(item) + " is listed twice");
      }
      out.push_back(*p);
    }
    start = end + 1;
  }
  if (out.empty()) {
    return fail(ErrorCode::kInvalidArgument,
                "the list of free parameters is empty (known: " + allNames() + ")");
  }
  return out;
}

double getParam(const belt::BeltParams& b, BeltParam p) {
  switch (p) {
    case BeltParam::kJ_M:
      return b.J_M;
    case BeltParam::kJ_L:
      return b.J_L;
    case BeltParam::kK_L:
      return b.K_L;
    case BeltParam::kD_L:
      return b.D_L;
    case BeltParam::kKp:
      return b.Kp;
    case BeltParam::kKv:
      return b.Kv;
  }
  FLEXTEACH_DEMAND(false, "getParam: a BeltParam outside the enumeration");
  return 0.0;
}

void setParam(belt::BeltParams& b, BeltParam p, double value) {
  switch (p) {
    case BeltParam::kJ_M:
      b.J_M = value;
      return;
    case BeltParam::kJ_L:
      b.J_L = value;
      return;
    case BeltParam::kK_L:
      b.K_L = value;
      return;
    case BeltParam::kD_L:
      b.D_L = value;
      return;
    case BeltParam::kKp:
      b.Kp = value;
      return;
    case BeltParam::kKv:
      b.Kv = value;
      return;
  }
  FLEXTEACH_DEMAND(false, "setParam: a BeltParam outside the enumeration");
}

std::vector<BeltParam> defaultFreeParams() {
  return {BeltParam::kJ_M, BeltParam::kJ_L, BeltParam::kK_L, BeltParam::kD_L};
}

namespace detail {

Result<void> validateFreeParams(std::string_view prefix_view, const belt::BeltParams& initial,
                                const std::vector<BeltParam>& free,
                                const std::vector<std::pair<BeltParam, ParamBounds>>& bounds) {
  const std::string prefix(prefix_view);
  if (free.empty() || free.size() > kBeltParamCount) {
    return fail(ErrorCode::kInvalidArgument,
                prefix + ".free must list 1 to 6 parameters, got " + std::to_string(free.size()));
  }
  for (std::size_t i = 0; i < free.size(); ++i) {
    for (std::size_t j = 0; j < i; ++j) {
      if (free[i] == free[j]) {
        return fail(ErrorCode::kInvalidArgument,
                    prefix + ".free lists " + std::string(beltParamName(free[i])) + " twice");
      }
    }
  }
  for (const auto& [p, b] : bounds) {
    const std::string field = prefix + ".bounds." + std::string(beltParamName(p));
    if (auto r = requireNonNegative(field + ".lower", b.lower, beltParamUnit(p)); !r) return r;
    if (!(b.upper > b.lower)) {
      return fail(ErrorCode::kInvalidArgument, field + ".upper must be > lower (" +
                                                   formatNumber(b.lower) + "), got " +
                                                   formatNumber(b.upper));
    }
    const double v = getParam(initial, p);
    if (!(v >= b.lower && v <= b.upper)) {
      return fail(ErrorCode::kInvalidArgument,
                  "the initial " + std::string(beltParamName(p)) + " = " + formatNumber(v) + " " +
                      std::string(beltParamUnit(p)) + " lies outside its bounds [" +
                      formatNumber(b.lower) + ", " + formatNumber(b.upper) + "]");
    }
  }
  return {};
}

}  // namespace detail

Result<void> IdentifyParams::validate() const {
  if (auto r = initial.validate(); !r) return r;
  if (auto r = detail::validateFreeParams("identify", initial, free, bounds); !r) return r;
  if (auto r = requireInRange("identify.max_offset_s", max_offset_s, 0.0, 10.0, "s"); !r) return r;
  if (min_samples < 10) {
    return fail(ErrorCode::kInvalidArgument,
                "identify.min_samples must be >= 10, got " + std::to_string(min_samples));
  }
  if (auto r = requirePositive("identify.min_excitation", min_excitation, "rad"); !r) return r;
  if (!(uniform_tolerance > 0.0 && uniform_tolerance <= 0.5)) {
    return fail(
        ErrorCode::kInvalidArgument,
        "identify.uniform_tolerance must be in (0, 0.5], got " + formatNumber(uniform_tolerance));
  }
  if (!(rank_tolerance > 0.0 && rank_tolerance < 1.0)) {
    return fail(ErrorCode::kInvalidArgument,
                "identify.rank_tolerance must be in (0, 1), got " + formatNumber(rank_tolerance));
  }
  if (max_evaluations < 0) {
    return fail(ErrorCode::kInvalidArgument,
                "identify.max_evaluations must be >= 0, got " + std::to_string(max_evaluations));
  }
  return {};
}

}  // namespace flexteach::identification
