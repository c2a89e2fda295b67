#pragma once
// The parameter metadata: one table per project kind (name, symbol, unit, typical range, default,
// tooltip). The parameter panel is generated from it and the undo commands apply edits through
// it, so a field exists in exactly one place. Keys are the JSON paths the core's validation
// messages start with ("drive.J_L must be > 0 kg·m², got -1e-05").

#include <cstddef>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <QString>
#include <QStringList>

#include "flexteach/io/project.hpp"

namespace flexteach::ui {

enum class ParamType {
  kNumber,    // a double
  kOptional,  // a std::optional<double>; NaN stands for "not set"
  kChoice,    // an enum; the value is the index into `choices`
};

struct ParamMeta {
  std::string key;   // JSON path, e.g. "drive.J_L"
  QString group;     // section of the panel: "Drive", "Motion", …
  QString name;      // "Load inertia"
  QString symbol;    // rich text: "J<sub>L</sub>"
  QString unit;      // "kg·m²" ("1" for dimensionless)
  double min = 0.0;  // typical range, shown in the tooltip (the core decides validity)
  double max = 0.0;
  double def = 0.0;  // default of the core's parameter struct
  QString tooltip;   // meaning, from docs/design.md
  ParamType type = ParamType::kNumber;
  QStringList choices;        // kChoice: the JSON names, in enum order
  QStringList choice_labels;  // kChoice: what the combo box shows
  double step = 0.0;          // additive spin-box step; 0: relative steps of 1 %
  double (*get)(const io::Project&) = nullptr;
  void (*set)(io::Project&, double) = nullptr;
};

using ParamTable = std::vector<ParamMeta>;

// The table of a kind; references stay valid for the program's lifetime.
// The arm's section of Hosono's settings (the Parameters dock notes there what the last run
// used: armMethodNote).
inline QString iltSection() { return QStringLiteral("Inverse Laplace (ILT)"); }

const ParamTable& paramTable(io::ProjectKind kind);
const ParamMeta* findParam(io::ProjectKind kind, std::string_view key);

// The field of the parameter table an error is about: its Error::field when that is a key of
// the kind's table (multi projects: "axes[i].<key of a belt or arm table>"), else "" (not
// about one field, or about one the table does not show). The message text is never read.
std::string markedField(io::ProjectKind kind, const Error& error);

// Runs each section's validate() and maps the messages to their fields. A message that names no
// field of the table is stored under the key "". Multi projects: every axis, keys prefixed
// with axisKeyPrefix(i); an axis' general message is stored under "" prefixed "axes[i] (name): ".
std::map<std::string, std::string> validationErrors(const io::Project& project);

// Multi-axis projects are edited axis by axis: the fields of axis i have the keys
// "axes[i].<key of the axis kind's table>" ("axes[1].drive.K_L"), the JSON path of the field.
std::string axisKeyPrefix(std::size_t axis);  // "axes[1]."
struct AxisField {
  std::size_t axis = 0;
  std::string key;  // in the axis kind's table
};
std::optional<AxisField> splitAxisKey(std::string_view key);
// The table an axis is edited with (belt or arm); the belt table when `axis` does not exist.
io::ProjectKind axisEditKind(const io::Project& project, std::size_t axis);
// Any key of `project`, a multi project's axis keys included: its metadata (nullptr when
// unknown), its value (NaN when unknown) and an edit (false when unknown).
const ParamMeta* findProjectParam(const io::Project& project, std::string_view key);
double paramValue(const io::Project& project, std::string_view key);
bool setParamValue(io::Project& project, std::string_view key, double value);

// The errors the panel shows for the fields with keys `prefix` + key (prefix stripped); the
// other axes' errors become the general message (key ""). Prefix "": the errors unchanged.
std::map<std::string, std::string> panelErrors(const std::map<std::string, std::string>& errors,
                                               const std::string& prefix);

// A value as the panel shows it: shortest form with up to 10 significant digits ("1.5e-5").
QString formatValue(double value);
// The tooltip of a field: meaning, symbol, unit, typical range and default.
QString fullTooltip(const ParamMeta& meta);

}  // namespace flexteach::ui
