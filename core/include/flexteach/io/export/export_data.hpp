#pragma once
// The input of every exporter: one sampled signal with its period, optionally its velocity and
// its exact closed form, the metadata stamped into each file, and (for .mat) the other series of
// the run. Exporters know nothing of belts or arms; pipeline/export_run.hpp builds this from a run.

#include <functional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "flexteach/common/error.hpp"

namespace flexteach::io::exporting {

struct ExportMetadata {
  std::string project_name;
  std::string project_hash;        // io::projectHash (16 hex digits)
  std::string signal_name;         // "u", "r", "motor"
  std::string signal_description;  // for people, e.g. "taught data u = F·r"
  std::string flexteach_version;   // empty: flexteach::kVersionString
  std::string created;             // ISO 8601 UTC ("2026-12-14T19:30:00Z"); empty: now
};

struct ExportSignal {
  double T = 0.0;            // s, sample period: values[k] is θ(kT), k = 0 … N−1
  Eigen::VectorXd values;    // rad
  Eigen::VectorXd velocity;  // rad/s, same length as values, or empty
  // Exact closed form (rad, rad/s at t [s]), when the signal has one; used to resample to a
  // controller cycle and for PVT velocities. Empty: linear interpolation / finite differences
  // (stated in the file's metadata).
  std::function<double(double)> exact_position;
  std::function<double(double)> exact_velocity;
  std::string exact_form;  // what the closed form is, e.g. "piecewise-quadratic objective"
  // N·m, the motor torque that goes with the motion (for torque feed-forward), same length as
  // values, or empty. Resampled linearly to a controller cycle.
  Eigen::VectorXd torque;
};

// Another series of the run (written by the .mat exporter), on the same grid t = kT.
struct ExportSeries {
  std::string name;  // a MATLAB identifier, e.g. "motor_pos"
  std::string unit;  // SI, e.g. "rad", "rad/s", "N*m"
  Eigen::VectorXd values;
};

struct ExportData {
  ExportSignal signal;
  ExportMetadata meta;
  std::vector<ExportSeries> series;

  // Errors (kInvalidArgument): T not finite and > 0, fewer than 2 samples, a non-finite sample
  // (index and value named), a velocity or torque series of another length, a series of another
  // length.
  [[nodiscard]] Result<void> validate() const;
};

// Current UTC time as ISO 8601 ("2026-12-14T19:30:00Z").
std::string utcNow();

}  // namespace flexteach::io::exporting
