#include <nlohmann/json.hpp>
#include <string>

#include "flexteach/io/export/formats.hpp"
#include "text_common.hpp"

namespace flexteach::io::exporting {

Result<Rendered> JsonExporter::render(const ExportData& data, const ExportParams& params_in) const {
  ExportParams params = params_in;
  params.format = format();
  const bool velocity =
      static_cast<bool>(data.signal.exact_position) || data.signal.velocity.size() != 0;
  auto p = prepareSignal(data, params, params.cycle.value_or(data.signal.T), velocity, false);
  if (!p) return fail(p.error());
  const auto n = static_cast<std::size_t>(p->size());
  nlohmann::json meta = nlohmann::json::object();
  for (const auto& [k, v] : detail::metadata(data, params, p->source_T, p->cycle, n, p->resampling,
                                             p->velocity_source)) {
    meta[k] = v;
  }
  // Numbers as numbers (the strings above keep the text formats' spelling).
  meta["format_version"] = detail::kFileFormatVersion;
  meta["scale"] = params.scale();
  meta["T_s"] = p->source_T;
  meta["cycle_s"] = p->cycle;
  meta["samples"] = n;
  std::vector<double> t(p->t.data(), p->t.data() + n);
  std::vector<double> values(p->value.data(), p->value.data() + n);
  nlohmann::json j{{"format", "flexteach-export"},
                   {"format_version", detail::kFileFormatVersion},
                   {"metadata", meta},
                   {"t", t},
                   {"values", values}};
  if (velocity) {
    j["velocity"] = std::vector<double>(p->velocity.data(), p->velocity.data() + n);
  }
  if (p->counts) j["counts"] = p->counts->positions;
  Rendered r{j.dump(1) + "\n", detail::summaryOf(params, *p)};
  return r;
}

}  // namespace flexteach::io::exporting
