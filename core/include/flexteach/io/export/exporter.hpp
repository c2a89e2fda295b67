#pragma once
// One interface for every controller format; one class per format (formats.hpp). An export
// checks everything a controller would reject (INT32 overflow, per-segment limits, cycle times)
// before anything is written, and writes the file with common::writeFileAtomically (checked
// writes, fsync, rename; mode kept, symlinks followed): a failed export, a full disk included,
// leaves an existing file untouched and no temporary file. The .mat file is checked after
// libmatio closes it, since libmatio does not report its own write errors.

#include <cstdint>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "flexteach/common/error.hpp"
#include "flexteach/common/warning.hpp"
#include "flexteach/io/export/export_data.hpp"
#include "flexteach/io/export/export_params.hpp"

namespace flexteach::io::exporting {

// What an export produced: the totals a commissioning engineer checks against the controller.
struct ExportSummary {
  Format format = Format::kCsv;
  std::string file;
  std::size_t samples = 0;  // rows / points / segments+1 written
  double cycle = 0.0;       // s, output grid (PVT: segment time)
  double source_T = 0.0;    // s
  std::string unit;         // output unit
  double scale = 1.0;       // output unit per rad, signed
  std::string resampling;   // "none", "exact", "linear"
  std::string velocity_source;
  std::optional<std::int64_t> final_count;            // counts (count-based output)
  std::optional<std::int64_t> peak_increment;         // counts per cycle
  std::optional<double> max_remainder;                // counts, rounding remainder carried (<= 0.5)
  double final_value = 0.0;                           // output unit, last sample before rounding
  nlohmann::json details = nlohmann::json::object();  // format-specific (DT, 0x60C2, …)
  std::vector<Warning> warnings;
};

// {"format", "file", "samples", "cycle", "T", "unit", "scale", "resampling", "velocity_source",
//  "final_value", "final_count"?, "peak_increment"?, "max_remainder"?, "details", "warnings"}.
nlohmann::json summaryJson(const ExportSummary& summary);

// A rendered text file and its summary (for previews and tests); binary formats have no text.
struct Rendered {
  std::string text;
  ExportSummary summary;
};

class Exporter {
 public:
  virtual ~Exporter() = default;
  [[nodiscard]] virtual Format format() const = 0;
  [[nodiscard]] virtual std::string_view extension() const = 0;  // ".csv", ".dmc", …
  // Checks and renders the file content without writing. kUnsupported for binary formats.
  [[nodiscard]] virtual Result<Rendered> render(const ExportData& data,
                                                const ExportParams& params) const = 0;
  // Checks, renders and writes `path` atomically. Errors: those of render; kIo naming the file
  // and the cause ("No space left on device", ...) when it cannot be written.
  [[nodiscard]] virtual Result<ExportSummary> write(const ExportData& data,
                                                    const ExportParams& params,
                                                    const std::filesystem::path& path) const;
};

// The exporter of params.format.
std::unique_ptr<Exporter> makeExporter(Format format);

// makeExporter(params.format)->write(data, params, path).
Result<ExportSummary> exportToFile(const ExportData& data, const ExportParams& params,
                                   const std::filesystem::path& path);

}  // namespace flexteach::io::exporting
