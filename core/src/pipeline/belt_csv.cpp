#include "flexteach/pipeline/belt_csv.hpp"

#include <array>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "flexteach/common/atomic_file.hpp"
#include "flexteach/io/csv_writer.hpp"

namespace flexteach::pipeline {

namespace {

const std::vector<std::string> kColumns = {"t",        "r",         "r_vel",     "r_acc",
                                           "u",        "motor_pos", "motor_vel", "motor_acc",
                                           "load_pos", "load_vel",  "load_acc",  "load_ideal"};

// The columns of one chunk, in kColumns' order.
std::array<const double*, 12> columnsOf(const BeltChunk& c) {
  return {c.t,         c.r_pos,     c.r_vel,    c.r_acc,    c.u,        c.motor_pos,
          c.motor_vel, c.motor_acc, c.load_pos, c.load_vel, c.load_acc, c.load_ideal};
}

}  // namespace

Result<void> writeBeltCsv(const BeltRun& run, const std::filesystem::path& path) {
  const trajectory::Trajectory& r = run.objective;
  const BeltSeries& s = run.compensated;
  const auto n = static_cast<Eigen::Index>(run.metrics.samples);
  if (r.t.size() != n || s.load_pos.size() != n || run.load_ideal.size() != n) {
    return fail(ErrorCode::kInvalidArgument,
                "the run has no series to write (run it with BeltRunOptions::series)");
  }
  return io::writeCsv(path, {{kColumns[0], &r.t},
                             {kColumns[1], &r.pos},
                             {kColumns[2], &r.vel},
                             {kColumns[3], &r.acc},
                             {kColumns[4], &s.u},
                             {kColumns[5], &s.motor_pos},
                             {kColumns[6], &s.motor_vel},
                             {kColumns[7], &s.motor_acc},
                             {kColumns[8], &s.load_pos},
                             {kColumns[9], &s.load_vel},
                             {kColumns[10], &s.load_acc},
                             {kColumns[11], &run.load_ideal}});
}

Result<BeltRun> runBeltWritingCsv(const io::Project& project, BeltRunOptions options,
                                  const std::filesystem::path& path) {
  std::optional<Result<BeltRun>> run;
  auto written = common::writeFileAtomically(path, [&](common::TempFile& file) -> Result<void> {
    io::CsvRowWriter writer(file, kColumns);
    bool any = false;
    options.chunk_sink = [&](const BeltChunk& c) -> Result<void> {
      if (c.k0 == 0 && any) {  // the run starts over (run_belt.hpp)
        if (auto r = writer.restart(); !r) return r;
      }
      any = true;
      return writer.append(columnsOf(c), c.count);
    };
    run = runBelt(project, options);
    if (!*run) return fail(run->error());
    return writer.finish();
  });
  if (!written) return fail(written.error());
  return std::move(*run);
}

}  // namespace flexteach::pipeline
