#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include "flexteach/common/validate.hpp"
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

// The last, shorter segment lengthened to a whole number of `step` seconds: its end point takes
// the closed form there, or holds the last sample (position and velocity).
void lengthenLastSegment(const ExportData& data, const ExportParams& params, double step,
                         PvtPoints& q) {
  const Eigen::Index j = q.t.size() - 1;
  const double steps = q.segment_time[j] / step;
  const double whole = std::ceil(steps - 1e-9);
  if (std::abs(steps - whole) <= 1e-9 * whole) return;
  q.segment_time[j] = whole * step;
  q.t[j] = q.t[j - 1] + q.segment_time[j];
  if (data.signal.exact_position) {
    q.position[j] = params.scale() * data.signal.exact_position(q.t[j]);
    q.velocity[j] = params.scale() * data.signal.exact_velocity(q.t[j]);
  }
}

Result<PvtPrepared> preparePvt(const ExportData& data, const ExportParams& params,
                               double time_step = 0.0) {
  auto pts = pvtPoints(data, params);
  if (!pts) return fail(pts.error());
  PvtPrepared out;
  out.points = std::move(*pts);
  if (time_step > 0.0) lengthenLastSegment(data, params, time_step, out.points);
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

// PMAC constants: plain decimal, no exponent; `decimals` places, trailing zeros dropped.
std::string pmacNumber(double value, int decimals) {
  char buf[400];
  std::snprintf(buf, sizeof buf, "%.*f", decimals, value);
  std::string s = buf;
  if (s.find('.') != std::string::npos) {
    while (s.back() == '0') s.pop_back();
    if (s.back() == '.') s.pop_back();
  }
  if (s == "-0") s = "0";
  return s;
}

constexpr int kPmacDecimals = 10;  // positions and velocities, output unit (and per second)

double pmacStep(PmacTimeBase base) { return base == PmacTimeBase::kWholeMs ? 1e-3 : 0.25e-6; }

Result<void> checkPmacSegmentTime(const PvtParams& pvt) {
  const double step = pmacStep(pvt.pmac_time_base);
  const double steps = pvt.segment_time / step;
  if (std::abs(steps - std::round(steps)) <= 1e-9 * steps) return {};
  const double below = std::max(1.0, std::floor(steps)) * step, above = std::ceil(steps) * step;
  return fail(ErrorCode::kInvalidArgument,
              "pvt.segment_time " + formatNumber(pvt.segment_time) +
                  " s is not a whole number of " +
                  (pvt.pmac_time_base == PmacTimeBase::kWholeMs
                       ? std::string("ms (PMAC rounds PVT times to whole ms; Turbo PMAC with "
                                     "I42 = 0 takes 0.25 µs steps: --pmac-time-base quarter-us)")
                       : std::string("0.25 µs steps (Turbo PMAC, I42 = 0)")) +
                  ": nearest " + formatNumber(below) + " s or " + formatNumber(above) + " s");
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
  if (auto v = params.validate(); !v) return fail(v.error());
  if (auto c = checkPmacSegmentTime(params.pvt); !c) return fail(c.error());
  const double step = pmacStep(params.pvt.pmac_time_base);
  auto p = preparePvt(data, params, step);
  if (!p) return fail(p.error());
  const PvtPoints& q = p->points;
  const std::string axis(1, params.pvt.pmac_axis);
  auto pos = [&](Eigen::Index j) {
    return p->counts ? positionText(*p, j) : pmacNumber(q.position[j], kPmacDecimals);
  };
  const bool ms = params.pvt.pmac_time_base == PmacTimeBase::kWholeMs;
  std::string text = ";FlexTeach PMAC PVT motion program (velocity per second: Isx90 = 1000)\n";
  text += detail::metadataLines(p->metadata, ";");
  text += std::string(";pvt_time_base=") +
          (ms ? "whole ms (PMAC; Turbo PMAC I42 = 1)" : "0.25 us (Turbo PMAC I42 = 0)") + "\n";
  text += ";start=" + axis + pos(0) + " (the axis must rest there)\n";
  text += "CLOSE\nOPEN PROG " + std::to_string(params.pvt.pmac_program) + " CLEAR\nABS\n";
  long long current = -1;
  for (Eigen::Index j = 1; j < q.t.size(); ++j) {
    const long long steps = std::llround(q.segment_time[j] / step);
    if (steps != current) {
      text += "PVT" + pmacNumber(static_cast<double>(steps) * step * 1e3, ms ? 0 : 5) + "\n";
      current = steps;
    }
    text += axis + pos(j) + ":" + pmacNumber(q.velocity[j], kPmacDecimals) + "\n";
  }
  text += "CLOSE\n";
  p->summary.details["pmac_time_base"] = pmacTimeBaseName(params.pvt.pmac_time_base);
  return Rendered{std::move(text), std::move(p->summary)};
}

}  // namespace flexteach::io::exporting
