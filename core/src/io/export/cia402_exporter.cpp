// CiA 402 position table (docs/export.md "CiA 402"). 0x60C2 interpolation time period:
// :01 mantissa UNSIGNED8, :02 exponent INTEGER8, cycle = :01 · 10^:02 s; many drives accept
// only :02 = −3 (whole ms), some −3/−4, so the exponent is −3 unless asked otherwise.
// Feed-forward: 0x60B1 velocity offset INTEGER32 (velocity units), 0x60B2 torque offset
// INTEGER16 (‰ of the rated torque 0x6076).
#include <cmath>
#include <limits>
#include <string>

#include "flexteach/common/validate.hpp"
#include "flexteach/io/export/formats.hpp"
#include "text_common.hpp"

namespace flexteach::io::exporting {

namespace {
Result<void> checkAllowed(double cycle, const std::vector<double>& allowed) {
  if (allowed.empty()) return {};
  std::string list;
  for (double c : allowed) {
    if (std::abs(c - cycle) <= 1e-9 * cycle) return {};
    list += (list.empty() ? "" : ", ") + formatNumber(c);
  }
  return fail(ErrorCode::kInvalidArgument, "cycle " + formatNumber(cycle) +
                                               " s is not accepted by the drive family: allowed " +
                                               list + " s");
}

// round(x) as an integer of the given range, or an error naming the row and the object.
Result<std::int64_t> toInteger(double x, double lo, double hi, std::size_t k, double cycle,
                               const std::string& what) {
  const double r = std::round(x);
  if (!std::isfinite(r) || r < lo || r > hi) {
    return fail(ErrorCode::kInvalidArgument,
                "cia402: " + what + " at index " + std::to_string(k) + " (t = " +
                    formatNumber(static_cast<double>(k) * cycle) + " s) is " + formatNumber(x) +
                    ", outside [" + formatNumber(lo) + ", " + formatNumber(hi) + "]");
  }
  return static_cast<std::int64_t>(r);
}

struct FeedForward {
  std::vector<std::int64_t> velocity, torque;  // per row, empty when not asked for
};

Result<FeedForward> feedForward(const ExportData& data, const ExportParams& params,
                                const PreparedSignal& p) {
  const Cia402Params& c = params.cia402;
  FeedForward ff;
  const auto n = static_cast<std::size_t>(p.size());
  if (c.velocity_feedforward) {
    for (std::size_t k = 0; k < n; ++k) {
      auto v = toInteger(c.velocity_scale * p.velocity[static_cast<Eigen::Index>(k)], -2147483648.0,
                         2147483647.0, k, p.cycle, "velocity offset 0x60B1 (INTEGER32)");
      if (!v) return fail(v.error());
      ff.velocity.push_back(*v);
    }
  }
  if (c.torque_feedforward) {
    if (data.signal.torque.size() == 0) {
      return fail(ErrorCode::kInvalidArgument,
                  "cia402.torque_feedforward: the signal " + data.meta.signal_name +
                      " has no torque series (belt projects export one with u)");
    }
    const Eigen::VectorXd tau = resampleLinear(data.signal.torque, data.signal.T, p.t);
    const double sign = params.invert ? -1.0 : 1.0;
    for (std::size_t k = 0; k < n; ++k) {
      const double permille = sign * 1000.0 * tau[static_cast<Eigen::Index>(k)] / c.rated_torque;
      auto t = toInteger(permille, -32768.0, 32767.0, k, p.cycle,
                         "torque offset 0x60B2 (INTEGER16, ‰ of rated torque)");
      if (!t) return fail(t.error());
      ff.torque.push_back(*t);
    }
  }
  return ff;
}
}  // namespace

Result<Rendered> Cia402Exporter::render(const ExportData& data,
                                        const ExportParams& params_in) const {
  ExportParams params = params_in;
  params.format = format();
  if (auto v = params.validate(); !v) return fail(v.error());
  const Cia402Params& cia = params.cia402;
  const double cycle = params.cycle.value_or(data.signal.T);
  auto enc = encodeCiaCycle(cycle, cia.exponent);
  if (!enc) {
    return fail(ErrorCode::kInvalidArgument,
                enc.error().message + " (cia402.exponent / --cia-exponent changes 0x60C2:02)");
  }
  if (auto a = checkAllowed(cycle, cia.allowed_cycles); !a) return fail(a.error());
  auto p = prepareSignal(data, params, cycle, cia.velocity_feedforward, cia.relative);
  if (!p) return fail(p.error());
  auto ff = feedForward(data, params, *p);
  if (!ff) return fail(ff.error());
  const RoundedCounts& c = *p->counts;
  const auto n = c.positions.size();
  detail::KeyValues kv =
      detail::metadata(data, params, p->source_T, p->cycle, n, p->resampling, p->velocity_source);
  kv.emplace_back("object_0x60C2_01", std::to_string(enc->mantissa));
  kv.emplace_back("object_0x60C2_02", std::to_string(enc->exponent));
  kv.emplace_back("interpolation_time",
                  std::to_string(enc->mantissa) + "e" + std::to_string(enc->exponent) + " s");
  kv.emplace_back("reference", cia.relative
                                   ? "relative (add the actual position 0x6064 at the start)"
                                   : "absolute");
  kv.emplace_back("target_object", "0x607A (CSP, mode 8) or 0x60C1:01 (IP, mode 7), INT32");
  if (cia.velocity_feedforward) {
    kv.emplace_back("velocity_offset", "0x60B1 INTEGER32 = round(" +
                                           detail::shortest(cia.velocity_scale) +
                                           " x velocity [counts/s])");
  }
  if (cia.torque_feedforward) {
    kv.emplace_back("torque_offset", "0x60B2 INTEGER16 = round(1000 x torque / rated torque " +
                                         detail::shortest(cia.rated_torque) + " N*m) [permille]");
  }
  kv.emplace_back("final_count", std::to_string(c.finalCount()));
  kv.emplace_back("peak_increment", std::to_string(c.peak_increment));
  std::string text = detail::metadataLines(kv, "#");
  text += "index,target_position";
  if (cia.velocity_feedforward) text += ",velocity_offset";
  if (cia.torque_feedforward) text += ",torque_offset";
  text += "\n";
  for (std::size_t k = 0; k < n; ++k) {
    text += std::to_string(k) + "," + std::to_string(c.positions[k]);
    if (cia.velocity_feedforward) text += "," + std::to_string(ff->velocity[k]);
    if (cia.torque_feedforward) text += "," + std::to_string(ff->torque[k]);
    text += "\n";
  }
  Rendered r{std::move(text), detail::summaryOf(params, *p)};
  r.summary.details = {{"mantissa_0x60C2_01", enc->mantissa},
                       {"exponent_0x60C2_02", enc->exponent},
                       {"reference", cia.relative ? "relative" : "absolute"},
                       {"velocity_feedforward", cia.velocity_feedforward},
                       {"torque_feedforward", cia.torque_feedforward}};
  return r;
}

}  // namespace flexteach::io::exporting
