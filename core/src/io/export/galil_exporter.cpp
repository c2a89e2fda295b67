// Galil DMC contour mode program (docs/export.md "Galil"). Command reference facts relied on:
// CD n: |n| <= 32762 counts per segment, `CD 0=0` ends the contour; DT n: segment time 2^n
// samples of TM (n = 1 … 8), DT -1 pauses the contour so that the buffer can be pre-loaded, a
// positive DT resumes it; the contour buffer holds 511 segments and _CM is its free space
// (511 = empty, the contour is done); TM n: servo sample time in µs (default 1000).
#include <algorithm>
#include <string>
#include <vector>

#include "flexteach/common/validate.hpp"
#include "flexteach/io/export/formats.hpp"
#include "text_common.hpp"

namespace flexteach::io::exporting {

namespace {
constexpr std::size_t kGalilLine = 80;  // characters per DMC program line

// A comment line: ASCII only, at most 80 characters.
std::string galilComment(const std::string& text) {
  std::string line = "'";
  for (char ch : text) {
    if (line.size() >= kGalilLine) break;
    line += (static_cast<unsigned char>(ch) < 0x80) ? ch : '?';
  }
  return line + "\n";
}

// Appends CD commands for increments [from, to) packed into lines of at most 80 characters.
class ProgramText {
 public:
  explicit ProgramText(std::string commas) : commas_(std::move(commas)) {}
  void line(const std::string& text) {
    flush();
    body_ += text + "\n";
    ++lines_;
  }
  void segments(const std::vector<std::int64_t>& d, std::size_t from, std::size_t to) {
    for (std::size_t k = from; k < to; ++k) {
      const std::string cmd = "CD " + commas_ + std::to_string(d[k]);
      if (!pending_.empty() && pending_.size() + 1 + cmd.size() > kGalilLine) flush();
      pending_ += (pending_.empty() ? "" : ";") + cmd;
    }
    flush();
  }
  [[nodiscard]] const std::string& body() const { return body_; }
  [[nodiscard]] std::size_t lines() const { return lines_; }

 private:
  void flush() {
    if (pending_.empty()) return;
    body_ += pending_ + "\n";
    ++lines_;
    pending_.clear();
  }
  std::string commas_, body_, pending_;
  std::size_t lines_ = 0;
};

Result<void> checkIncrements(const RoundedCounts& c, double seg, std::int64_t limit) {
  for (std::size_t k = 0; k < c.increments.size(); ++k) {
    const std::int64_t d = c.increments[k];
    if (d <= limit && d >= -limit) continue;
    return fail(ErrorCode::kInvalidArgument,
                "galil: segment " + std::to_string(k + 1) +
                    " (t = " + formatNumber(static_cast<double>(k) * seg) + " … " +
                    formatNumber(static_cast<double>(k + 1) * seg) + " s) has an increment of " +
                    std::to_string(d) + " counts, above the per-segment limit ±" +
                    std::to_string(limit) +
                    " (galil.max_increment; CD allows ±32762): lower counts_per_rev, gear_ratio "
                    "or the segment time");
  }
  return {};
}

// The program: TM (or a check of it), CM, DT -1 and a pre-load of up to 511 segments, DT n
// (the contour starts), then blocks of `block` segments, each after `JS #FEED` has waited for
// that much free space, and the end (CD 0=0, wait until the buffer is empty).
ProgramText galilProgram(const GalilParams& g, const GalilTiming& timing,
                         const std::vector<std::int64_t>& d) {
  ProgramText text(std::string(static_cast<std::size_t>(g.axis - 'A'), ','));
  const std::string tm = detail::shortest(timing.tm_us);
  text.line("#CONTOUR");
  text.line(g.set_tm ? "TM " + tm : "JP #TMERR,_TM<>" + tm);
  text.line("CM " + std::string(1, g.axis));
  text.line("DT -1");
  const std::size_t preload = std::min<std::size_t>(d.size(), kGalilContourBuffer);
  text.segments(d, 0, preload);
  text.line("DT " + std::to_string(timing.dt));
  const auto block = static_cast<std::size_t>(g.block);
  for (std::size_t k = preload; k < d.size(); k += block) {
    text.line("JS #FEED");
    text.segments(d, k, std::min(d.size(), k + block));
  }
  text.line("JS #FEED");
  text.line("CD " + std::string(static_cast<std::size_t>(g.axis - 'A'), ',') + "0=0");
  text.line("#WAIT");
  text.line("JP #WAIT,_CM<>" + std::to_string(kGalilContourBuffer));
  text.line("EN");
  text.line("#FEED");
  text.line("JP #FEED,_CM<" + std::to_string(g.block));
  text.line("EN");
  if (!g.set_tm) {
    text.line("#TMERR");
    text.line("MG \"FlexTeach contour: needs TM " + tm + " us, the controller has\",_TM");
    text.line("EN");
  }
  return text;
}
}  // namespace

Result<Rendered> GalilExporter::render(const ExportData& data,
                                       const ExportParams& params_in) const {
  ExportParams params = params_in;
  params.format = format();
  if (auto v = params.validate(); !v) return fail(v.error());
  const GalilParams& g = params.galil;
  auto timing = chooseGalilTiming(data.signal.T, params.cycle, *g.tm_us);
  if (!timing) return fail(timing.error());
  auto p = prepareSignal(data, params, timing->segment_time, false, true);
  if (!p) return fail(p.error());
  const RoundedCounts& c = *p->counts;
  const double seg = timing->segment_time;
  if (auto r = checkIncrements(c, seg, g.max_increment); !r) return fail(r.error());
  const ProgramText prog = galilProgram(g, *timing, c.increments);
  const std::size_t preload = std::min<std::size_t>(c.increments.size(), kGalilContourBuffer);

  std::string text = galilComment("FlexTeach Galil contour mode program (TM, CM, DT, CD, _CM)");
  detail::KeyValues kv = detail::metadata(data, params, p->source_T, p->cycle, c.positions.size(),
                                          p->resampling, "none");
  const std::string tm = detail::shortest(timing->tm_us);
  kv.emplace_back("galil", "DT " + std::to_string(timing->dt) + " = 2^" +
                               std::to_string(timing->dt) + " x TM " + tm +
                               " us = " + detail::shortest(seg) + " s");
  kv.emplace_back("tm", g.set_tm ? "set by the program (TM " + tm + ")"
                                 : "checked (_TM must be " + tm + ", else MG and stop)");
  kv.emplace_back("buffer", "511; pre-load " + std::to_string(preload) +
                                " (DT -1), then blocks of " + std::to_string(g.block) +
                                " when _CM >= " + std::to_string(g.block));
  kv.emplace_back("segments", std::to_string(c.increments.size()));
  kv.emplace_back("final_count", std::to_string(c.finalCount()) + " (sum of all CD increments)");
  kv.emplace_back("peak_increment", std::to_string(c.peak_increment));
  for (const auto& [k, v] : kv) text += galilComment(k + "=" + v);
  text += prog.body();
  const std::size_t lines = prog.lines();
  Rendered r{std::move(text), detail::summaryOf(params, *p)};
  r.summary.details = {{"dt", timing->dt},
                       {"tm_us", timing->tm_us},
                       {"tm", g.set_tm ? "set" : "checked"},
                       {"segment_time", seg},
                       {"segments", c.increments.size()},
                       {"preload", preload},
                       {"block", g.block},
                       {"buffer", kGalilContourBuffer},
                       {"duration_s", static_cast<double>(c.increments.size()) * seg},
                       {"program_lines", lines}};
  if (timing->resampled) {
    r.summary.warnings.push_back(
        {"galil_resampled", "the signal (T = " + formatNumber(data.signal.T) +
                                " s) was resampled to the Galil segment time " + formatNumber(seg) +
                                " s (DT " + std::to_string(timing->dt) + ")"});
  }
  if (lines > g.max_lines) {
    r.summary.warnings.push_back(
        {"galil_program_lines",
         "the program has " + std::to_string(lines) +
             " lines, more than galil.max_lines = " + std::to_string(g.max_lines) +
             ": it does not fit the controller's program memory; use a longer segment time or "
             "send it in parts"});
  }
  return r;
}

}  // namespace flexteach::io::exporting
