// LinuxCNC halstreamer input (docs/export.md "LinuxCNC"). The streamer's FIFO holds depth − 1
// samples: halstreamer blocks when it is full, so `loadusr -w halstreamer` started while the
// streamer does not run (thread not started, or enable = 0) deadlocks unless depth > N. The
// summary gives the HAL commands with depth = N + 1 (up to kMaxDepth) and the streamer held
// (enable = 0) until the whole file is in the FIFO, so the first sample is played first.
#include <string>
#include <vector>

#include "flexteach/io/export/formats.hpp"
#include "text_common.hpp"

namespace flexteach::io::exporting {

namespace {
constexpr std::size_t kMaxStreamerDepth = 1u << 20;  // 16 MiB of FIFO per f/s32 channel

std::vector<std::string> halCommands(std::size_t samples, long long period_ns, bool counts) {
  const bool fits = samples + 1 <= kMaxStreamerDepth;
  const std::size_t depth = fits ? samples + 1 : kMaxStreamerDepth;
  std::vector<std::string> c{
      "loadrt threads name1=flexteach-thread period1=" + std::to_string(period_ns) + " fp1=1",
      "loadrt streamer depth=" + std::to_string(depth) + " cfg=" + (counts ? "s" : "f"),
      "addf streamer.0 flexteach-thread",
      "setp streamer.0.enable 0",
      "net flexteach-cmd streamer.0.pin.0",
      "start",
  };
  if (fits) {
    c.emplace_back("loadusr -w halstreamer FILE");  // returns once all N lines are in the FIFO
  } else {
    // Longer than the FIFO: halstreamer in the background keeps refilling it while it plays.
    c.emplace_back("loadusr halstreamer FILE");
    c.emplace_back("loadusr -w sleep 1");
  }
  c.emplace_back("setp streamer.0.enable 1");
  return c;
}

std::string halSnippet(const std::vector<std::string>& commands, std::size_t samples) {
  bool placeholder = false;
  for (const auto& c : commands) placeholder = placeholder || c.find("FILE") != std::string::npos;
  std::string s = "# FlexTeach: play " + std::to_string(samples) +
                  " samples through streamer.0 (halrun -f this file). Connect flexteach-cmd to\n"
                  "# the position command, e.g. net flexteach-cmd => joint.0.motor-pos-cmd" +
                  (placeholder ? "; replace FILE by the exported file" : "") + "\n";
  for (const auto& c : commands) s += c + "\n";
  return s;
}
}  // namespace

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
  const long long period = std::llround(p->cycle * 1e9);
  const auto commands = halCommands(n, period, p->counts.has_value());
  r.summary.details = {{"pin_type", p->counts ? "s32" : "float"},
                       {"thread_period_ns", period},
                       {"streamer_depth", n + 1 <= kMaxStreamerDepth ? n + 1 : kMaxStreamerDepth},
                       {"hal_commands", commands},
                       {"hal_snippet", halSnippet(commands, n)}};
  return r;
}

Result<ExportSummary> LinuxCncExporter::write(const ExportData& data, const ExportParams& params,
                                              const std::filesystem::path& path) const {
  auto s = Exporter::write(data, params, path);
  if (!s) return s;
  auto commands = s->details["hal_commands"].get<std::vector<std::string>>();
  for (auto& c : commands) {
    if (const auto at = c.find("FILE"); at != std::string::npos) c.replace(at, 4, path.string());
  }
  s->details["hal_commands"] = commands;
  s->details["hal_snippet"] = halSnippet(commands, s->samples);
  return s;
}

}  // namespace flexteach::io::exporting
