#pragma once
// The series of a belt run as CSV (`flexteach-cli belt --csv`): t, r, r_vel, r_acc, u, motor_pos,
// motor_vel, motor_acc, load_pos, load_vel, load_acc, load_ideal (s, rad, rad/s, rad/s²; load_ideal
// = H·r, u the compensated taught data), one row per sample, every value in its shortest
// round-trip form (io/csv_writer.hpp). Both functions write the same bytes for the same run.

#include <filesystem>

#include "flexteach/common/error.hpp"
#include "flexteach/io/project.hpp"
#include "flexteach/pipeline/run_belt.hpp"

namespace flexteach::pipeline {

// From a run with series (BeltRunOptions::series). Errors: kInvalidArgument when the run has no
// series; kIo naming the file (written atomically: an existing file stays on any failure).
Result<void> writeBeltCsv(const BeltRun& run, const std::filesystem::path& path);

// Runs the belt pipeline and writes its CSV while the run streams (options.series false: the
// run keeps no series, memory O(1) in N plus the file's 64 KiB buffer; options.chunk_sink is
// replaced). The file is written atomically: a failed or cancelled run, a full disk or a
// read-only folder leave no new file and an existing one untouched. Errors: runBelt's, and kIo
// naming the file.
Result<BeltRun> runBeltWritingCsv(const io::Project& project, BeltRunOptions options,
                                  const std::filesystem::path& path);

}  // namespace flexteach::pipeline
