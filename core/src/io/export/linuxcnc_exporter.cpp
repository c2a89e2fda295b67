#include <string>

#include "flexteach/io/export/formats.hpp"
#include "text_common.hpp"

namespace flexteach::io::exporting {

Result<Rendered> LinuxCncExporter::render(const ExportData& data,
                                          const ExportParams& params_in) const {
  ExportParams params = params_in;
  params.format = format();
  auto p = prepareSignal(data, params, params.cycle.value_or(data.signal.T), false, false);
  if (!p) return fail(p.error());
  std::string text;
  const auto n = static_cast<std::size_t>(p->size());
  for (std::size_t k = 0; k < n; ++k) {
    text += p->counts ? std::to_string(p->counts->positions[k])
                      : detail::g17(p->value[static_cast<Eigen::Index>(k)]);
    text += "\n";
  }
  Rendered r{std::move(text), detail::summaryOf(params, *p)};
  const char* type = p->counts ? "s" : "f";
  r.summary.details = {
      {"pin_type", p->counts ? "s32" : "float"},
      {"thread_period_ns", static_cast<long long>(std::llround(p->cycle * 1e9))},
      {"hal", std::string("loadrt streamer depth=1024 cfg=") + type +
                  "  (add streamer.0 to a thread with period " +
                  std::to_string(std::llround(p->cycle * 1e9)) + " ns), then halstreamer < FILE"}};
  return r;
}

}  // namespace flexteach::io::exporting
