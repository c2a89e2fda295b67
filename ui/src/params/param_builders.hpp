#pragma once
// Helpers shared by the per-kind parameter tables.
#include <cmath>
#include <limits>
#include <optional>

#include "flexteach/ui/params/param_table.hpp"

namespace flexteach::ui::detail {

inline constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

inline double fromOptional(const std::optional<double>& v) { return v ? *v : kNaN; }
inline std::optional<double> toOptional(double v) {
  return std::isnan(v) ? std::nullopt : std::optional<double>(v);
}

ParamMeta makeNumber(std::string key, QString group, QString name, QString symbol, QString unit,
                     double lo, double hi, double def, QString tooltip,
                     double (*get)(const io::Project&), void (*set)(io::Project&, double));

ParamTable makeBeltTable();
ParamTable makeArmTable();

}  // namespace flexteach::ui::detail
