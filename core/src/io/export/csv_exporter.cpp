#include <string>

#include "flexteach/io/export/formats.hpp"
#include "text_common.hpp"

namespace flexteach::io::exporting {

Result<Rendered> CsvExporter::render(const ExportData& data, const ExportParams& params_in) const {
  ExportParams params = params_in;
  params.format = format();
  const bool velocity =
      static_cast<bool>(data.signal.exact_position) || data.signal.velocity.size() != 0;
  auto p = prepareSignal(data, params, params.cycle.value_or(data.signal.T), velocity, false);
  if (!p) return fail(p.error());
  const auto n = static_cast<std::size_t>(p->size());
  std::string text = detail::metadataLines(
      detail::metadata(data, params, p->source_T, p->cycle, n, p->resampling, p->velocity_source),
      "#");
  const std::string column = detail::valueColumn(data, params);
  text += "t_s," + column;
  if (velocity) {
    text += "," + (data.meta.signal_name.empty() ? std::string("value") : data.meta.signal_name) +
            "_vel_" + std::string(unitName(params.unit)) + "/s";
  }
  text += "\n";
  for (std::size_t k = 0; k < n; ++k) {
    const auto i = static_cast<Eigen::Index>(k);
    text += detail::g17(p->t[i]) + ",";
    text += p->counts ? std::to_string(p->counts->positions[k]) : detail::g17(p->value[i]);
    if (velocity) text += "," + detail::g17(p->velocity[i]);
    text += "\n";
  }
  Rendered r{std::move(text), detail::summaryOf(params, *p)};
  return r;
}

}  // namespace flexteach::io::exporting
