#pragma once
// Readers of the controller files, written from the controllers' documentation (not from the
// exporters): what a drive master or a controller would take from the file.
#include <cmath>
#include <cstdint>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "export_test_util.hpp"

namespace flexteach::io::exporting::test {

// CiA 402 table: 0x60C2:01 (UNSIGNED8 mantissa) and :02 (INTEGER8 exponent) from the header,
// the column names, and one row per cycle: INT32 targets (0x607A / 0x60C1:01), optional
// INTEGER32 velocity offsets (0x60B1) and INTEGER16 torque offsets (0x60B2).
struct CiaTable {
  int mantissa = 0, exponent = 0;
  std::vector<std::string> columns;
  std::vector<std::int64_t> targets, velocity, torque;
  [[nodiscard]] double cycle() const {
    double c = mantissa;
    for (int e = exponent; e < 0; ++e) c /= 10.0;
    return c;
  }
};

inline std::int64_t ciaInteger(const std::string& cell, std::int64_t lo, std::int64_t hi) {
  std::size_t used = 0;
  const long long v = std::stoll(cell, &used);
  if (used != cell.size() || v < lo || v > hi) throw std::runtime_error("bad cell " + cell);
  return v;
}

inline CiaTable readCiaTable(const std::string& text) {
  CiaTable t;
  t.mantissa = static_cast<int>(ciaInteger(metaValue(text, "object_0x60C2_01"), 1, 255));
  t.exponent = static_cast<int>(ciaInteger(metaValue(text, "object_0x60C2_02"), -128, 127));
  std::string header;
  const auto rows = csvRows(text, &header);
  std::stringstream hs(header);
  for (std::string c; std::getline(hs, c, ',');) t.columns.push_back(c);
  for (std::size_t k = 0; k < rows.size(); ++k) {
    if (rows[k].size() != t.columns.size()) throw std::runtime_error("row with another width");
    if (ciaInteger(rows[k][0], 0, INT64_MAX) != static_cast<std::int64_t>(k)) {
      throw std::runtime_error("index out of order");
    }
    for (std::size_t c = 1; c < t.columns.size(); ++c) {
      const std::string& name = t.columns[c];
      if (name == "target_position") {
        t.targets.push_back(ciaInteger(rows[k][c], INT32_MIN, INT32_MAX));
      } else if (name == "velocity_offset") {
        t.velocity.push_back(ciaInteger(rows[k][c], INT32_MIN, INT32_MAX));
      } else if (name == "torque_offset") {
        t.torque.push_back(ciaInteger(rows[k][c], INT16_MIN, INT16_MAX));
      } else {
        throw std::runtime_error("unknown column " + name);
      }
    }
  }
  return t;
}

// Delta Tau PMAC motion program (PVT mode): `;` comments, CLOSE, OPEN PROG n CLEAR, ABS,
// PVT{time in ms}, and moves {axis}{position}:{velocity}. Constants are plain decimal numbers:
// an exponent (1e-05) is rejected, as is a PVT time finer than `time_step_ms`.
struct PmacMove {
  double time_ms = 0.0;  // segment time of this move
  double position = 0.0, velocity = 0.0;
};
struct PmacProgram {
  int number = 0;
  bool absolute = false;
  std::vector<PmacMove> moves;
};

inline double pmacConstant(const std::string& s) {
  if (s.empty() || s.find_first_not_of("-0123456789.") != std::string::npos ||
      s.find('-', 1) != std::string::npos) {
    throw std::runtime_error("not a plain PMAC constant: " + s);
  }
  return std::stod(s);
}

inline PmacProgram readPmacProgram(const std::string& text, char axis, double time_step_ms) {
  PmacProgram p;
  bool open = false;
  double time_ms = -1.0;
  for (const auto& line : lines(text)) {
    if (line.empty() || line[0] == ';') continue;
    if (line == "CLOSE") {
      open = false;
    } else if (line.rfind("OPEN PROG ", 0) == 0) {
      std::stringstream ss(line.substr(10));
      std::string clear;
      ss >> p.number >> clear;
      if (clear != "CLEAR") throw std::runtime_error("OPEN PROG without CLEAR");
      open = true;
    } else if (!open) {
      throw std::runtime_error("command outside an open program: " + line);
    } else if (line == "ABS") {
      p.absolute = true;
    } else if (line.rfind("PVT", 0) == 0) {
      time_ms = pmacConstant(line.substr(3));
      const double steps = time_ms / time_step_ms;
      if (std::abs(steps - std::round(steps)) > 1e-9 * steps || time_ms <= 0.0) {
        throw std::runtime_error("PVT time not a whole number of steps: " + line);
      }
    } else if (line[0] == axis && line.find(':') != std::string::npos) {
      if (time_ms < 0.0) throw std::runtime_error("move before PVT");
      const auto colon = line.find(':');
      p.moves.push_back(
          {time_ms, pmacConstant(line.substr(1, colon - 1)), pmacConstant(line.substr(colon + 1))});
    } else {
      throw std::runtime_error("unknown PMAC line: " + line);
    }
  }
  if (open) throw std::runtime_error("program not closed");
  return p;
}

}  // namespace flexteach::io::exporting::test
