// The multi-axis sections of a project (kind "multi"): "axes", each axis with the sections of a
// belt or an arm project, parsed by the same functions with the axis' JSON path as prefix.

#include <algorithm>
#include <cmath>
#include <nlohmann/json.hpp>
#include <set>

#include "flexteach/common/validate.hpp"
#include "project_sections.hpp"

namespace flexteach::io {

using nlohmann::json;

std::string_view axisKindName(AxisKind kind) { return kind == AxisKind::kArm ? "arm" : "belt"; }

Result<void> LoadInertiaTable::validate(std::string_view prefix) const {
  const std::string p(prefix);
  if (position.size() != J_L.size()) {
    return failAt(ErrorCode::kInvalidArgument, p + ".J_L",
                  p + ".position and " + p + ".J_L must have the same length, got " +
                      std::to_string(position.size()) + " and " + std::to_string(J_L.size()));
  }
  if (position.size() < 2) {
    return failAt(ErrorCode::kInvalidArgument, p + ".position",
                  p + " needs at least 2 points, got " + std::to_string(position.size()));
  }
  for (std::size_t i = 0; i < position.size(); ++i) {
    const std::string idx = "[" + std::to_string(i) + "]";
    if (auto r = requireFinite(p + ".position" + idx, position[i], "rad"); !r) return r;
    if (auto r = requirePositive(p + ".J_L" + idx, J_L[i], "kg·m²"); !r) return r;
    if (i > 0 && !(position[i] > position[i - 1])) {
      // Both entries named: either may be the wrong one.
      const std::string prev = "[" + std::to_string(i - 1) + "]";
      return failAt(ErrorCode::kInvalidArgument, p + ".position" + idx,
                    p + ".position must be strictly increasing, got " +
                        formatNumber(position[i - 1]) + " at " + p + ".position" + prev + " then " +
                        formatNumber(position[i]) + " at " + p + ".position" + idx);
    }
  }
  return {};
}

double LoadInertiaTable::at(double pos) const {
  if (position.empty()) return 0.0;
  if (pos <= position.front()) return J_L.front();
  if (pos >= position.back()) return J_L.back();
  const auto it = std::upper_bound(position.begin(), position.end(), pos);
  const std::size_t i = static_cast<std::size_t>(it - position.begin());  // position[i-1] <= pos
  const double f = (pos - position[i - 1]) / (position[i] - position[i - 1]);
  return J_L[i - 1] + f * (J_L[i] - J_L[i - 1]);
}

Result<void> MultiProject::validate() const {
  if (axes.empty() || axes.size() > kMaxAxes) {
    return failAt(ErrorCode::kInvalidArgument, "axes",
                  "axes must hold 1 … " + std::to_string(kMaxAxes) + " axes, got " +
                      std::to_string(axes.size()));
  }
  std::set<std::string> names;
  for (std::size_t i = 0; i < axes.size(); ++i) {
    const AxisProject& a = axes[i];
    const std::string path = "axes[" + std::to_string(i) + "]";
    if (a.name.empty()) {
      return failAt(ErrorCode::kInvalidArgument, path + ".name",
                    path + ".name must be a non-empty string");
    }
    if (!names.insert(a.name).second) {
      return failAt(
          ErrorCode::kInvalidArgument, path + ".name",
          path + ".name \"" + a.name + "\" is used by another axis (names must be unique)");
    }
    if (a.kind == AxisKind::kBelt) {
      // The section validators name their fields from the section; the axis is their root.
      if (auto r = a.belt.validate(); !r) return fail(r.error().under(path));
      if (!a.belt.motion.moves.empty()) {
        return failAt(ErrorCode::kInvalidArgument, path + ".motion.moves",
                      path +
                          ".motion.moves must be empty in a multi-axis project (each axis makes "
                          "one move of motion.distance; sequences are not synchronised), got " +
                          std::to_string(a.belt.motion.moves.size()) + " moves");
      }
      if (a.load_inertia_table) {
        if (auto r = a.load_inertia_table->validate(path + ".load_inertia_table"); !r) return r;
      }
    } else {
      if (auto r = a.arm.validate(); !r) return fail(r.error().under(path));
      if (a.load_inertia_table) {
        return failAt(ErrorCode::kInvalidArgument, path + ".load_inertia_table",
                      path + ".load_inertia_table is for belt axes only (this axis is an arm)");
      }
    }
  }
  return {};
}

Result<Project> axisProject(const Project& project, std::size_t index) {
  if (project.kind != ProjectKind::kMulti) {
    return fail(ErrorCode::kInvalidArgument, "axisProject needs a multi-axis project, got kind " +
                                                 std::string(projectKindName(project.kind)));
  }
  if (index >= project.multi.axes.size()) {
    return fail(ErrorCode::kInvalidArgument,
                "axis index " + std::to_string(index) + " is out of range (the project has " +
                    std::to_string(project.multi.axes.size()) + " axes)");
  }
  const AxisProject& a = project.multi.axes[index];
  Project p;
  p.kind = a.kind == AxisKind::kArm ? ProjectKind::kArm : ProjectKind::kBelt;
  p.name = project.name + " / " + a.name;
  p.notes = project.notes;
  p.belt = a.belt;
  p.arm = a.arm;
  return p;
}

namespace detail {

namespace {

Result<void> parseNumberList(const json& v, const std::string& path, std::vector<double>& out) {
  if (!v.is_array()) {
    return failAt(ErrorCode::kParse, path,
                  path + " must be a list of numbers, got " + describeJson(v));
  }
  out.clear();
  for (std::size_t i = 0; i < v.size(); ++i) {
    if (!v[i].is_number()) {
      const std::string element = path + "[" + std::to_string(i) + "]";
      return failAt(ErrorCode::kParse, element,
                    element + " must be a number, got " + describeJson(v[i]));
    }
    out.push_back(v[i].get<double>());
  }
  return {};
}

Result<void> parseTable(const json& value, const std::string& path, LoadInertiaTable& t) {
  auto r = ObjectReader::make(value, path);
  if (!r) return fail(r.error());
  for (auto [key, field] : {std::pair{"position", &t.position}, {"J_L", &t.J_L}}) {
    auto v = r->child(key);
    if (!v) return fail(v.error());
    if (!*v) return failAt(ErrorCode::kParse, r->pathOf(key), r->pathOf(key) + " is required");
    if (auto x = parseNumberList(**v, r->pathOf(key), *field); !x) return x;
  }
  return r->finish();
}

Result<void> parseAxis(const json& value, const std::string& path, AxisProject& a) {
  auto r = ObjectReader::make(value, path);
  if (!r) return fail(r.error());
  if (!r->has("name")) {
    return failAt(ErrorCode::kParse, r->pathOf("name"), r->pathOf("name") + " is required");
  }
  if (auto x = r->string("name", a.name); !x) return x;
  std::string kind = "belt";
  if (auto x = r->string("kind", kind); !x) return x;
  if (kind == "belt") {
    a.kind = AxisKind::kBelt;
    if (auto x = parseBeltSections(*r, a.belt); !x) return x;  // paths from the axis
    auto t_child = r->child("load_inertia_table");
    if (!t_child) return fail(t_child.error());
    if (const json* t = *t_child) {
      LoadInertiaTable table;
      if (auto x = parseTable(*t, r->pathOf("load_inertia_table"), table); !x) return x;
      a.load_inertia_table = std::move(table);
    }
  } else if (kind == "arm") {
    a.kind = AxisKind::kArm;
    if (auto x = parseArmSections(*r, a.arm); !x) return x;
  } else {
    return failAt(ErrorCode::kParse, r->pathOf("kind"),
                  r->pathOf("kind") + " must be \"belt\" or \"arm\", got \"" + kind + "\"");
  }
  return r->finish();
}

}  // namespace

Result<void> parseMultiSections(ObjectReader& root, MultiProject& out) {
  auto axes_child = root.child("axes");
  if (!axes_child) return fail(axes_child.error());
  const json* axes = *axes_child;
  if (!axes) return failAt(ErrorCode::kParse, "axes", "axes is required in a multi-axis project");
  if (!axes->is_array()) return failAt(ErrorCode::kParse, "axes", "axes must be a list of axes");
  out.axes.clear();
  for (std::size_t i = 0; i < axes->size(); ++i) {
    AxisProject a;
    if (auto x = parseAxis((*axes)[i], "axes[" + std::to_string(i) + "]", a); !x) return x;
    out.axes.push_back(std::move(a));
  }
  return {};
}

void writeMultiSections(const MultiProject& in, json& root) {
  json axes = json::array();
  for (const AxisProject& a : in.axes) {
    json j;
    j["name"] = a.name;
    j["kind"] = std::string(axisKindName(a.kind));
    if (a.kind == AxisKind::kBelt) {
      writeBeltSections(a.belt, j);
      if (a.load_inertia_table) {
        j["load_inertia_table"] = {{"position", a.load_inertia_table->position},
                                   {"J_L", a.load_inertia_table->J_L}};
      }
    } else {
      writeArmSections(a.arm, j);
    }
    axes.push_back(std::move(j));
  }
  root["axes"] = std::move(axes);
}

}  // namespace detail

}  // namespace flexteach::io
