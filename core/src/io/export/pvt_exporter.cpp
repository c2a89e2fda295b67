#include <cmath>
#include <string>

#include "flexteach/io/export/formats.hpp"
#include "text_common.hpp"

namespace flexteach::io::exporting {

namespace {
struct PvtPrepared {
  PvtPoints points;
  std::optional<RoundedCounts> counts;  // unit counts: the rounded positions
  ExportSummary summary;
  detail::KeyValues metadata;
};

Result<PvtPrepared> preparePvt(const ExportData& data, const ExportParams& params) {
  auto pts = pvtPoints(data, params);
  if (!pts) return fail(pts.error());
  PvtPrepared out;
  out.points = std::move(*pts);
  const PvtPoints& q = out.points;
  const auto n = static_cast<std::size_t>(q.t.size());
  if (params.unit == Unit::kCounts) {
    auto c = roundCounts(q.position, false, params.pvt.segment_time);
    if (!c) return fail(c.error());
    out.counts = std::move(*c);
  }
  out.metadata = detail::metadata(data, params, data.signal.T, params.pvt.segment_time, n,
                                  q.resampling, q.velocity_source);
  out.metadata.emplace_back("segment_time_s", detail::shortest(params.pvt.segment_time));
  out.metadata.emplace_back("velocity_unit", std::string(unitName(params.unit)) + "/s");
  ExportSummary& s = out.summary;
  s.format = params.format;
  s.samples = n;
  s.cycle = params.pvt.segment_time;
  s.source_T = data.signal.T;
  s.unit = std::string(unitName(params.unit));
  s.scale = params.scale();
  s.resampling = q.resampling;
  s.velocity_source = q.velocity_source;
  s.final_value = q.position[q.t.size() - 1];
  if (out.counts) {
    s.final_count = out.counts->finalCount();
    s.peak_increment = out.counts->peak_increment;
    s.max_remainder = out.counts->max_remainder;
  }
  s.details = {{"segment_time", params.pvt.segment_time},
               {"points", n},
               {"last_segment_time", q.segment_time[q.t.size() - 1]}};
  return out;
}

std::string positionText(const PvtPrepared& p, Eigen::Index j) {
  return p.counts ? std::to_string(p.counts->positions[static_cast<std::size_t>(j)])
                  : detail::g17(p.points.position[j]);
}
}  // namespace

Result<Rendered> PvtTableExporter::render(const ExportData& data,
                                          const ExportParams& params_in) const {
  ExportParams params = params_in;
  params.format = format();
  auto p = preparePvt(data, params);
  if (!p) return fail(p.error());
  const std::string u(unitName(params.unit));
  std::string text = detail::metadataLines(p->metadata, "#");
  text += "t_s,position_" + u + ",velocity_" + u + "/s,segment_time_s\n";
  const PvtPoints& q = p->points;
  for (Eigen::Index j = 0; j < q.t.size(); ++j) {
    text += detail::g17(q.t[j]) + "," + positionText(*p, j) + "," + detail::g17(q.velocity[j]) +
            "," + detail::g17(q.segment_time[j]) + "\n";
  }
  return Rendered{std::move(text), std::move(p->summary)};
}

Result<Rendered> PmacExporter::render(const ExportData& data, const ExportParams& params_in) const {
  ExportParams params = params_in;
  params.format = format();
  auto p = preparePvt(data, params);
  if (!p) return fail(p.error());
  const PvtPoints& q = p->points;
  const std::string axis(1, params.pvt.pmac_axis);
  std::string text = ";FlexTeach PMAC PVT motion program (velocity per second: Isx90 = 1000)\n";
  text += detail::metadataLines(p->metadata, ";");
  text += ";start=" + axis + positionText(*p, 0) + " (the axis must rest there)\n";
  text += "CLOSE\nOPEN PROG " + std::to_string(params.pvt.pmac_program) + " CLEAR\nABS\n";
  double current_ms = -1.0;
  for (Eigen::Index j = 1; j < q.t.size(); ++j) {
    const double ms = q.segment_time[j] * 1e3;
    if (std::abs(ms - current_ms) > 1e-9 * ms) {
      text += "PVT" + detail::shortest(ms) + "\n";
      current_ms = ms;
    }
    text += axis + positionText(*p, j) + ":" + detail::g17(q.velocity[j]) + "\n";
  }
  text += "CLOSE\n";
  return Rendered{std::move(text), std::move(p->summary)};
}

}  // namespace flexteach::io::exporting
