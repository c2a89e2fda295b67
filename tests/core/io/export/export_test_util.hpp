#pragma once
// Signals for the exporter tests, built from the trajectory planner (the belt run is not needed).

#include <fstream>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "flexteach/io/export/export_data.hpp"
#include "flexteach/trajectory/planner.hpp"

namespace flexteach::io::exporting::test {

// The paper's move (6.28 rad, 24 rad/s, 4314 rad/s²) sampled at T with its exact closed form.
inline ExportData paperObjective(double T = 0.00025, double settle = 0.3) {
  trajectory::MotionParams m;
  m.T = T;
  m.settle_time = settle;
  auto tr = trajectory::planTrajectory(m);
  ExportData d;
  d.signal.T = T;
  d.signal.values = tr->pos;
  d.signal.velocity = tr->vel;
  const trajectory::PiecewiseQuadratic exact = tr->exact;
  d.signal.exact_position = [exact](double t) { return exact.evaluate(t).pos; };
  d.signal.exact_velocity = [exact](double t) { return exact.evaluate(t).vel; };
  d.signal.exact_form = "piecewise-quadratic objective";
  d.meta.project_name = "paper-belt";
  d.meta.project_hash = "0123456789abcdef";
  d.meta.signal_name = "r";
  d.meta.signal_description = "objective r";
  d.meta.flexteach_version = "0.1.0";
  d.meta.created = "2026-12-14T20:00:00Z";
  d.series.push_back({"r_vel", "rad/s", tr->vel});
  d.series.push_back({"r_acc", "rad/s^2", tr->acc});
  return d;
}

// A random walk (no closed form, no velocity), rad.
inline ExportData randomSignal(std::mt19937_64& rng, Eigen::Index n, double T, double step) {
  std::normal_distribution<double> g(0.0, step);
  ExportData d;
  d.signal.T = T;
  d.signal.values.resize(n);
  d.signal.values[0] = g(rng);
  for (Eigen::Index k = 1; k < n; ++k) d.signal.values[k] = d.signal.values[k - 1] + g(rng);
  d.meta.signal_name = "u";
  d.meta.created = "2026-12-14T20:00:00Z";
  return d;
}

inline std::vector<std::string> lines(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  for (std::string l; std::getline(in, l);) out.push_back(l);
  return out;
}

inline std::string readFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

// The rows after the `#` metadata and the header, split at commas.
inline std::vector<std::vector<std::string>> csvRows(const std::string& text,
                                                     std::string* header = nullptr) {
  std::vector<std::vector<std::string>> rows;
  bool seen_header = false;
  for (const auto& l : lines(text)) {
    if (l.empty() || l[0] == '#') continue;
    if (!seen_header) {
      seen_header = true;
      if (header) *header = l;
      continue;
    }
    std::vector<std::string> cells;
    std::stringstream ss(l);
    for (std::string c; std::getline(ss, c, ',');) cells.push_back(c);
    rows.push_back(cells);
  }
  return rows;
}

// The value of `#key=value` (or another prefix) in the text; empty when missing.
inline std::string metaValue(const std::string& text, const std::string& key,
                             const std::string& prefix = "#") {
  for (const auto& l : lines(text)) {
    if (l.rfind(prefix + key + "=", 0) == 0) return l.substr(prefix.size() + key.size() + 1);
  }
  return {};
}

}  // namespace flexteach::io::exporting::test
