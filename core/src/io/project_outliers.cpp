// mostUnusualField: the field a message about a non-finite result should point at. Every number
// of the project's canonical JSON is compared with the built-in default of the same key (the
// paper's cases), in decades: 1e308 for K_L = 51.3 is 306 decades off.
#include <cmath>
#include <nlohmann/json.hpp>
#include <string>

#include "flexteach/common/validate.hpp"
#include "flexteach/io/project.hpp"

namespace flexteach::io {

namespace {

using nlohmann::json;

double decadesOff(double value, double reference) {
  if (!std::isfinite(value)) return HUGE_VAL;
  if (value == reference) return 0.0;
  if (reference == 0.0) return std::abs(std::log10(std::abs(value)));  // scale 1
  if (value == 0.0 || (value < 0) != (reference < 0)) return 1000.0;   // beyond any ratio
  return std::abs(std::log10(value / reference));
}

struct Outlier {
  std::string path;
  double value = 0.0, reference = 0.0, score = -1.0;
};

// Walks `value` (a section of the project) beside `reference` (the same section by default).
void walk(const json& value, const json& reference, const std::string& path, Outlier& best) {
  if (value.is_number()) {
    const double v = value.get<double>();
    const double r = reference.is_number() ? reference.get<double>() : 0.0;
    const double score = decadesOff(v, r);
    if (score > best.score) best = Outlier{path, v, r, score};
    return;
  }
  if (value.is_object()) {
    for (auto it = value.begin(); it != value.end(); ++it) {
      const json& ref =
          reference.is_object() && reference.contains(it.key()) ? reference.at(it.key()) : json();
      walk(*it, ref, path.empty() ? it.key() : path + "." + it.key(), best);
    }
  } else if (value.is_array()) {
    for (std::size_t i = 0; i < value.size(); ++i) {
      // Arrays (moves, tables) are compared with the reference's first element, if any.
      const json& ref = reference.is_array() && !reference.empty() ? reference[0] : json();
      walk(value[i], ref, path + "[" + std::to_string(i) + "]", best);
    }
  }
}

json defaultsOf(ProjectKind kind) {
  Project p;
  p.kind = kind;
  return json::parse(serializeProject(p));
}

}  // namespace

std::string mostUnusualField(const Project& project) {
  const json doc = json::parse(serializeProject(project));
  Outlier best;
  if (project.kind == ProjectKind::kMulti) {
    const json belt = defaultsOf(ProjectKind::kBelt), arm = defaultsOf(ProjectKind::kArm);
    const json& axes = doc.at("axes");
    for (std::size_t i = 0; i < axes.size(); ++i) {
      const json& ref = axes[i].value("kind", "belt") == "arm" ? arm : belt;
      walk(axes[i], ref, "axes[" + std::to_string(i) + "]", best);
    }
  } else {
    walk(doc, defaultsOf(project.kind), "", best);
  }
  if (best.score <= 0.0) return {};
  return best.path + " = " + formatNumber(best.value) + " (the default is " +
         formatNumber(best.reference) + ")";
}

}  // namespace flexteach::io
