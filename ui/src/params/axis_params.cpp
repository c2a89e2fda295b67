// Multi-axis projects in the parameter machinery: an axis is edited through the single-axis
// table of its kind, on a single-axis copy that is written back (io::axisProject).
#include <charconv>
#include <cmath>

#include "flexteach/ui/params/param_table.hpp"

namespace flexteach::ui {

std::string axisKeyPrefix(std::size_t axis) { return "axes[" + std::to_string(axis) + "]."; }

std::optional<AxisField> splitAxisKey(std::string_view key) {
  if (key.substr(0, 5) != "axes[") return std::nullopt;
  const std::size_t close = key.find("].", 5);
  if (close == std::string_view::npos || close == 5) return std::nullopt;
  std::size_t axis = 0;
  const char* first = key.data() + 5;
  const char* last = key.data() + close;
  auto [ptr, ec] = std::from_chars(first, last, axis);
  if (ec != std::errc() || ptr != last) return std::nullopt;
  return AxisField{axis, std::string(key.substr(close + 2))};
}

io::ProjectKind axisEditKind(const io::Project& project, std::size_t axis) {
  if (project.kind != io::ProjectKind::kMulti || axis >= project.multi.axes.size()) {
    return io::ProjectKind::kBelt;
  }
  return project.multi.axes[axis].kind == io::AxisKind::kArm ? io::ProjectKind::kArm
                                                             : io::ProjectKind::kBelt;
}

const ParamMeta* findProjectParam(const io::Project& project, std::string_view key) {
  if (project.kind != io::ProjectKind::kMulti) return findParam(project.kind, key);
  auto field = splitAxisKey(key);
  if (!field || field->axis >= project.multi.axes.size()) return nullptr;
  return findParam(axisEditKind(project, field->axis), field->key);
}

double paramValue(const io::Project& project, std::string_view key) {
  const ParamMeta* meta = findProjectParam(project, key);
  if (!meta) return std::nan("");
  if (project.kind != io::ProjectKind::kMulti) return meta->get(project);
  auto single = io::axisProject(project, splitAxisKey(key)->axis);
  return single ? meta->get(*single) : std::nan("");
}

bool setParamValue(io::Project& project, std::string_view key, double value) {
  const ParamMeta* meta = findProjectParam(project, key);
  if (!meta) return false;
  if (project.kind != io::ProjectKind::kMulti) {
    meta->set(project, value);
    return true;
  }
  const std::size_t axis = splitAxisKey(key)->axis;
  auto single = io::axisProject(project, axis);
  if (!single) return false;
  meta->set(*single, value);
  io::AxisProject& a = project.multi.axes[axis];
  a.belt = single->belt;
  a.arm = single->arm;
  return true;
}

std::map<std::string, std::string> panelErrors(const std::map<std::string, std::string>& errors,
                                               const std::string& prefix) {
  if (prefix.empty()) return errors;
  std::map<std::string, std::string> out;
  for (const auto& [key, message] : errors) {
    if (key.size() > prefix.size() && key.compare(0, prefix.size(), prefix) == 0) {
      out.emplace(key.substr(prefix.size()), message);
    } else if (auto field = splitAxisKey(key)) {
      out.emplace("", "axes[" + std::to_string(field->axis) + "]." + field->key + ": " + message);
    } else {
      out.emplace("", message);
    }
  }
  return out;
}

}  // namespace flexteach::ui
