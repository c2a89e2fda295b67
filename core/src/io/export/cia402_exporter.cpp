#include <cmath>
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
}  // namespace

Result<Rendered> Cia402Exporter::render(const ExportData& data,
                                        const ExportParams& params_in) const {
  ExportParams params = params_in;
  params.format = format();
  if (auto v = params.validate(); !v) return fail(v.error());
  const double cycle = params.cycle.value_or(data.signal.T);
  auto enc = encodeCiaCycle(cycle, params.cia402.exponent);
  if (!enc) return fail(enc.error());
  if (auto a = checkAllowed(cycle, params.cia402.allowed_cycles); !a) return fail(a.error());
  auto p = prepareSignal(data, params, cycle, false, params.cia402.relative);
  if (!p) return fail(p.error());
  const RoundedCounts& c = *p->counts;
  const auto n = c.positions.size();
  detail::KeyValues kv =
      detail::metadata(data, params, p->source_T, p->cycle, n, p->resampling, "none");
  kv.emplace_back("object_0x60C2_01", std::to_string(enc->mantissa));
  kv.emplace_back("object_0x60C2_02", std::to_string(enc->exponent));
  kv.emplace_back("interpolation_time",
                  std::to_string(enc->mantissa) + "e" + std::to_string(enc->exponent) + " s");
  kv.emplace_back("reference", params.cia402.relative ? "relative" : "absolute");
  kv.emplace_back("target_object", "0x607A (CSP, mode 8) or 0x60C1:01 (IP, mode 7), INT32");
  kv.emplace_back("final_count", std::to_string(c.finalCount()));
  kv.emplace_back("peak_increment", std::to_string(c.peak_increment));
  std::string text = detail::metadataLines(kv, "#");
  text += "index,target_position\n";
  for (std::size_t k = 0; k < n; ++k) {
    text += std::to_string(k) + "," + std::to_string(c.positions[k]) + "\n";
  }
  Rendered r{std::move(text), detail::summaryOf(params, *p)};
  r.summary.details = {{"mantissa_0x60C2_01", enc->mantissa},
                       {"exponent_0x60C2_02", enc->exponent},
                       {"reference", params.cia402.relative ? "relative" : "absolute"}};
  return r;
}

}  // namespace flexteach::io::exporting
