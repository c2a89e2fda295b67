#pragma once
// One class per controller format. Every text format carries the metadata (format version,
// project name and hash, signal, unit and scaling, T, cycle, sample count, resampling, FlexTeach
// version, creation time) in its own comment syntax; values are written with %.17g (exact
// round trip) or as integer counts. See docs/cli.md, "export", for excerpts.

#include "flexteach/io/export/exporter.hpp"

namespace flexteach::io::exporting {

// Neutral CSV: `#key=value` lines, header `t_s,<signal>_<unit>[,<signal>_vel_<unit>/s]`, one
// row per cycle. With unit counts the position column holds the rounded counts.
class CsvExporter final : public Exporter {
 public:
  [[nodiscard]] Format format() const override { return Format::kCsv; }
  [[nodiscard]] std::string_view extension() const override { return ".csv"; }
  [[nodiscard]] Result<Rendered> render(const ExportData& data,
                                        const ExportParams& params) const override;
};

// JSON: {"format": "flexteach-export", "format_version": 1, "metadata": {…}, "t": […],
// "values": […], "velocity"?: […], "counts"?: […]}.
class JsonExporter final : public Exporter {
 public:
  [[nodiscard]] Format format() const override { return Format::kJson; }
  [[nodiscard]] std::string_view extension() const override { return ".json"; }
  [[nodiscard]] Result<Rendered> render(const ExportData& data,
                                        const ExportParams& params) const override;
};

// CiA 402 table: 0x60C2:01/02 in the header, then `index,target_position[,velocity_offset]
// [,torque_offset]` with one INT32 target (0x607A in CSP, 0x60C1:01 in IP mode) per cycle,
// absolute or relative to the first sample, and the optional feed-forward 0x60B1 (INTEGER32,
// drive velocity units) and 0x60B2 (INTEGER16, ‰ of the rated torque). Errors: unit not counts,
// a cycle that 0x60C2 cannot encode with Cia402Params::exponent (default −3; the message names
// the nearest encodable cycles) or that the drive family rejects (allowed_cycles), INT32 or
// INTEGER16 overflow, torque feed-forward without a torque series.
class Cia402Exporter final : public Exporter {
 public:
  [[nodiscard]] Format format() const override { return Format::kCia402; }
  [[nodiscard]] std::string_view extension() const override { return ".csv"; }
  [[nodiscard]] Result<Rendered> render(const ExportData& data,
                                        const ExportParams& params) const override;
};

// Galil DMC contour mode program: TM (set, or checked against _TM), CM, DT -1 and a pre-load of
// up to 511 segments, DT n, then blocks of GalilParams::block CD increments (several per line,
// ≤ 80 characters) each after a wait for that much free buffer space (JS #FEED on _CM), CD 0=0
// and a wait until the buffer is empty: the buffer is kept fed for any length. Errors: unit not
// counts, TM not given, timing (counts.hpp), an increment above GalilParams::max_increment
// (±32762 at most; segment, time and value named), INT32 overflow. Warning when the program has
// more lines than GalilParams::max_lines.
class GalilExporter final : public Exporter {
 public:
  [[nodiscard]] Format format() const override { return Format::kGalil; }
  [[nodiscard]] std::string_view extension() const override { return ".dmc"; }
  [[nodiscard]] Result<Rendered> render(const ExportData& data,
                                        const ExportParams& params) const override;
};

// Plain PVT table: `#key=value` lines, `t_s,position_<unit>,velocity_<unit>/s,segment_time_s`,
// one row per point decimated to PvtParams::segment_time (the last segment may be shorter).
class PvtTableExporter final : public Exporter {
 public:
  [[nodiscard]] Format format() const override { return Format::kPvt; }
  [[nodiscard]] std::string_view extension() const override { return ".csv"; }
  [[nodiscard]] Result<Rendered> render(const ExportData& data,
                                        const ExportParams& params) const override;
};

// Delta Tau PMAC motion program: OPEN PROG n CLEAR, ABS, PVT<ms>, X<pos>:<vel> (velocity in
// units per second: Isx90 = 1000), CLOSE. Numbers in plain decimal notation (10 decimals at
// most, never an exponent); segment times in whole ms or 0.25 µs steps (PvtParams::
// pmac_time_base); a segment time that is not a whole number of steps is refused, the last,
// shorter segment is lengthened to the next step.
class PmacExporter final : public Exporter {
 public:
  [[nodiscard]] Format format() const override { return Format::kPmac; }
  [[nodiscard]] std::string_view extension() const override { return ".pmc"; }
  [[nodiscard]] Result<Rendered> render(const ExportData& data,
                                        const ExportParams& params) const override;
};

// LinuxCNC halstreamer input: one line per thread period, nothing else (halstreamer reads every
// line as data): the position (%.17g, pin type f) or the counts (unit counts, pin type s32).
// The summary's details give `hal_commands` (a list) and `hal_snippet` (a ready .hal file):
// thread, streamer with depth N + 1 so that the whole file fits, addf, the streamer held until
// halstreamer has filled it; write() puts the file's path in place of FILE.
class LinuxCncExporter final : public Exporter {
 public:
  [[nodiscard]] Format format() const override { return Format::kLinuxCnc; }
  [[nodiscard]] std::string_view extension() const override { return ".txt"; }
  [[nodiscard]] Result<Rendered> render(const ExportData& data,
                                        const ExportParams& params) const override;
  [[nodiscard]] Result<ExportSummary> write(const ExportData& data, const ExportParams& params,
                                            const std::filesystem::path& path) const override;
};

// C header for firmware: `static const int32_t NAME[N]` (unit counts) or `static const double
// NAME[N]`, with NAME_COUNT / NAME_CYCLE_S macros and the metadata as comments.
class CHeaderExporter final : public Exporter {
 public:
  [[nodiscard]] Format format() const override { return Format::kCHeader; }
  [[nodiscard]] std::string_view extension() const override { return ".h"; }
  [[nodiscard]] Result<Rendered> render(const ExportData& data,
                                        const ExportParams& params) const override;
};

// MATLAB .mat (version 5, libmatio): `t`, the signal in the output unit (named after it), its
// velocity and counts when present, every run series in SI with `run_t`, and a struct `meta`:
// the metadata with numbers as doubles (T_s, cycle_s, samples, scale, …), the totals
// (final_value; final_count, peak_increment, max_remainder with unit counts) and unit_<name>
// for every variable. The summary's details.variables counts every variable, meta included.
class MatExporter final : public Exporter {
 public:
  [[nodiscard]] Format format() const override { return Format::kMat; }
  [[nodiscard]] std::string_view extension() const override { return ".mat"; }
  // kUnsupported: a .mat file is binary.
  [[nodiscard]] Result<Rendered> render(const ExportData& data,
                                        const ExportParams& params) const override;
  [[nodiscard]] Result<ExportSummary> write(const ExportData& data, const ExportParams& params,
                                            const std::filesystem::path& path) const override;
};

}  // namespace flexteach::io::exporting
