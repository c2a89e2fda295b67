#include <cctype>
#include <string>

#include "flexteach/io/export/formats.hpp"
#include "text_common.hpp"

namespace flexteach::io::exporting {

namespace {
constexpr std::size_t kPerLine = 8;

// Inside a /* */ comment: "*/" would end it early.
std::string commentSafe(std::string text) {
  for (std::size_t i = text.find("*/"); i != std::string::npos; i = text.find("*/", i)) {
    text.replace(i, 2, "* /");
  }
  return text;
}

std::string upper(const std::string& s) {
  std::string out = s;
  for (char& c : out) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  return out;
}
}  // namespace

Result<Rendered> CHeaderExporter::render(const ExportData& data,
                                         const ExportParams& params_in) const {
  ExportParams params = params_in;
  params.format = format();
  auto p = prepareSignal(data, params, params.cycle.value_or(data.signal.T), false, false);
  if (!p) return fail(p.error());
  const auto n = static_cast<std::size_t>(p->size());
  const std::string macro = upper(params.c_name);
  std::string text = "/* FlexTeach taught data for firmware (generated; do not edit).\n";
  for (const auto& [k, v] :
       detail::metadata(data, params, p->source_T, p->cycle, n, p->resampling, "none")) {
    text += " * " + commentSafe(k + "=" + v) + "\n";
  }
  if (p->counts) {
    text += " * final_count=" + std::to_string(p->counts->finalCount()) + "\n";
    text += " * peak_increment=" + std::to_string(p->counts->peak_increment) + "\n";
  }
  text += " * Element k is the position at t = k * " + macro + "_CYCLE_S.\n */\n";
  text += "#ifndef " + macro + "_H\n#define " + macro + "_H\n\n";
  text += p->counts ? "#include <stdint.h>\n\n" : "";
  text += "#define " + macro + "_COUNT " + std::to_string(n) + "u\n";
  text += "#define " + macro + "_CYCLE_S " + detail::shortest(p->cycle) + "\n\n";
  text += std::string("static const ") + (p->counts ? "int32_t " : "double ") + params.c_name +
          "[" + std::to_string(n) + "] = {\n";
  for (std::size_t k = 0; k < n; ++k) {
    if (k % kPerLine == 0) text += "  ";
    if (p->counts) {
      const std::int32_t c = p->counts->positions[k];
      // INT32_MIN has no literal of its own in C.
      text += c == INT32_MIN ? std::string("(-2147483647 - 1)") : std::to_string(c);
    } else {
      text += detail::g17(p->value[static_cast<Eigen::Index>(k)]);
    }
    text += k + 1 < n ? (k % kPerLine == kPerLine - 1 ? ",\n" : ", ") : "\n";
  }
  text += "};\n\n#endif /* " + macro + "_H */\n";
  Rendered r{std::move(text), detail::summaryOf(params, *p)};
  r.summary.details = {{"c_name", params.c_name}, {"type", p->counts ? "int32_t" : "double"}};
  return r;
}

}  // namespace flexteach::io::exporting
