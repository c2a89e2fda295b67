#include <string>

#include "flexteach/common/validate.hpp"
#include "flexteach/io/export/formats.hpp"
#include "text_common.hpp"

namespace flexteach::io::exporting {

namespace {
constexpr std::size_t kMaxLine = 80;  // characters per DMC program line

// A comment line: ASCII only, at most 80 characters.
std::string commentLine(const std::string& text) {
  std::string line = "'";
  for (char ch : text) {
    if (line.size() >= kMaxLine) break;
    line += (static_cast<unsigned char>(ch) < 0x80) ? ch : '?';
  }
  return line + "\n";
}
}  // namespace

Result<Rendered> GalilExporter::render(const ExportData& data,
                                       const ExportParams& params_in) const {
  ExportParams params = params_in;
  params.format = format();
  if (auto v = params.validate(); !v) return fail(v.error());
  auto timing = chooseGalilTiming(data.signal.T, params.cycle, params.galil.tm_us);
  if (!timing) return fail(timing.error());
  auto p = prepareSignal(data, params, timing->segment_time, false, true);
  if (!p) return fail(p.error());
  const RoundedCounts& c = *p->counts;
  const double seg = timing->segment_time;
  for (std::size_t k = 0; k < c.increments.size(); ++k) {
    const std::int64_t d = c.increments[k];
    if (d > params.galil.max_increment || d < -params.galil.max_increment) {
      return fail(ErrorCode::kInvalidArgument,
                  "galil: segment " + std::to_string(k + 1) +
                      " (t = " + formatNumber(static_cast<double>(k) * seg) + " … " +
                      formatNumber(static_cast<double>(k + 1) * seg) + " s) has an increment of " +
                      std::to_string(d) + " counts, above the per-segment limit ±" +
                      std::to_string(params.galil.max_increment) +
                      " (galil.max_increment): lower counts_per_rev, gear_ratio or the segment "
                      "time");
    }
  }
  const std::string commas(static_cast<std::size_t>(params.galil.axis - 'A'), ',');
  std::string text = commentLine("FlexTeach Galil contour mode program (CM, DT, CD)");
  detail::KeyValues kv = detail::metadata(data, params, p->source_T, p->cycle, c.positions.size(),
                                          p->resampling, "none");
  kv.emplace_back("galil", "DT " + std::to_string(timing->dt) + " = 2^" +
                               std::to_string(timing->dt) + " x TM " +
                               detail::shortest(timing->tm_us) + " us = " + detail::shortest(seg) +
                               " s");
  kv.emplace_back("segments", std::to_string(c.increments.size()));
  kv.emplace_back("final_count", std::to_string(c.finalCount()) + " (sum of all CD increments)");
  kv.emplace_back("peak_increment", std::to_string(c.peak_increment));
  for (const auto& [k, v] : kv) text += commentLine(k + "=" + v);
  std::string body = "#CONTOUR\nCM " + std::string(1, params.galil.axis) + "\nDT " +
                     std::to_string(timing->dt) + "\n";
  std::size_t lines = 3;
  std::string line;
  for (std::int64_t d : c.increments) {
    const std::string cmd = "CD " + commas + std::to_string(d);
    if (!line.empty() && line.size() + 1 + cmd.size() > kMaxLine) {
      body += line + "\n";
      ++lines;
      line.clear();
    }
    line += (line.empty() ? "" : ";") + cmd;
  }
  if (!line.empty()) {
    body += line + "\n";
    ++lines;
  }
  body += "CD " + commas + "0=0\n#WAIT\nJP #WAIT,_CM<>511\nEN\n";
  lines += 4;
  text += body;
  Rendered r{std::move(text), detail::summaryOf(params, *p)};
  r.summary.details = {{"dt", timing->dt},
                       {"tm_us", timing->tm_us},
                       {"segment_time", seg},
                       {"segments", c.increments.size()},
                       {"program_lines", lines}};
  if (timing->resampled) {
    r.summary.warnings.push_back(
        {"galil_resampled", "the signal (T = " + formatNumber(data.signal.T) +
                                " s) was resampled to the Galil segment time " + formatNumber(seg) +
                                " s (DT " + std::to_string(timing->dt) + ")"});
  }
  if (lines > params.galil.max_lines) {
    r.summary.warnings.push_back(
        {"galil_program_lines",
         "the program has " + std::to_string(lines) +
             " lines, more than galil.max_lines = " + std::to_string(params.galil.max_lines) +
             ": stream it from the host or use a longer segment time"});
  }
  return r;
}

}  // namespace flexteach::io::exporting
