#pragma once
// Small helpers the pipeline's records and JSON reports share (one definition each).

#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <nlohmann/json.hpp>

#include "flexteach/storage/records.hpp"

namespace flexteach::pipeline::detail {

inline constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// A finite number as itself, NaN and ±inf as null (JSON has no non-finite numbers).
inline nlohmann::json finiteOrNull(double x) {
  return std::isfinite(x) ? nlohmann::json(x) : nlohmann::json(nullptr);
}

// A stored series' samples as an Eigen vector (a copy).
inline Eigen::VectorXd toVector(const std::vector<double>& v) {
  return Eigen::Map<const Eigen::VectorXd>(v.data(), static_cast<Eigen::Index>(v.size()));
}

// Appends the uniform series v (dt s apart from t0 s) to the run record.
inline void addSeries(storage::RunRecord& r, const std::string& name, const std::string& unit,
                      double dt, double t0, const Eigen::VectorXd& v) {
  r.series.push_back({name, unit, dt, t0, std::vector<double>(v.data(), v.data() + v.size())});
}

}  // namespace flexteach::pipeline::detail
