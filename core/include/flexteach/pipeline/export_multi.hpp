#pragma once
// Export of a multi-axis run (issue 10): all axes together.
//
// csv and json: one file with a common time column t = k·T and one column per axis, named after
// the axis (`<axis>_<unit>`), on the common time line of run_multi.hpp: the value of axis i at
// row k is its signal at sample k − time_offset_i/T, its first value before it starts and its
// last value after it ends. Every axis must have the same period T (belt motion.T and arm
// tip_motion.T; otherwise kInvalidArgument naming the axes and periods), and every time_offset
// must be a whole number of periods. Values are scale()·θ (ExportParams); unit counts writes
// rounded integers. Resampling (params.cycle ≠ T) is not supported here (kUnsupported).
// Every other format (cia402, galil, pvt, pmac, linuxcnc, c_header, mat): one file per axis,
// written by the single-axis exporter from beltExportData / armExportData, each on the axis' own
// time base, named `<stem>-<axis><ext>` beside `path` (an axis name is sanitised to
// [A-Za-z0-9_-]).
// Files are written atomically; a failure on one axis leaves earlier axes' files written (the
// error names the axis).

#include <filesystem>
#include <string>
#include <vector>

#include "flexteach/common/error.hpp"
#include "flexteach/common/warning.hpp"
#include "flexteach/io/export/export_params.hpp"
#include "flexteach/io/export/exporter.hpp"
#include "flexteach/io/project.hpp"
#include "flexteach/pipeline/run_multi.hpp"

namespace flexteach::pipeline {

struct MultiExportFile {
  std::string axis;  // empty for the combined csv/json file
  io::exporting::ExportSummary summary;
};

struct MultiExportResult {
  std::vector<MultiExportFile> files;
  std::vector<Warning> warnings;
};

// The combined table (csv/json) before writing: for previews and tests.
struct MultiTable {
  double T = 0.0;                        // s
  Eigen::VectorXd t;                     // s, k·T
  std::vector<std::string> names;        // axis names
  std::vector<Eigen::VectorXd> columns;  // rad (unscaled), one per axis, same length as t
};
// Errors: as the csv/json case above (periods, offsets), a run with an axis without samples.
Result<MultiTable> multiTable(const MultiRun& run, io::exporting::SignalKind signal);

// The file name of axis `axis` for the per-axis formats: `<stem>-<axis><ext>` beside `path`.
std::filesystem::path axisExportPath(const std::filesystem::path& path, const std::string& axis,
                                     std::string_view extension);

// Errors: params invalid, the cases above, the exporters' errors (prefixed with the axis), kIo.
Result<MultiExportResult> exportMulti(const io::Project& project, const MultiRun& run,
                                      const io::exporting::ExportParams& params,
                                      const std::filesystem::path& path);

}  // namespace flexteach::pipeline
