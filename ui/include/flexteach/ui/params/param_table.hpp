#pragma once
// The parameter metadata: one table per project kind (name, symbol, unit, typical range, default,
// tooltip). The parameter panel is generated from it and the undo commands apply edits through
// it, so a field exists in exactly one place. Keys are the JSON paths the core's validation
// messages start with ("drive.J_L must be > 0 kg·m², got -1e-05").

#include <map>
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
  QString tooltip;   // meaning, from DESIGN.md
  ParamType type = ParamType::kNumber;
  QStringList choices;        // kChoice: the JSON names, in enum order
  QStringList choice_labels;  // kChoice: what the combo box shows
  double step = 0.0;          // additive spin-box step; 0: relative steps of 1 %
  double (*get)(const io::Project&) = nullptr;
  void (*set)(io::Project&, double) = nullptr;
};

using ParamTable = std::vector<ParamMeta>;

// The table of a kind; references stay valid for the program's lifetime.
const ParamTable& paramTable(io::ProjectKind kind);
const ParamMeta* findParam(io::ProjectKind kind, std::string_view key);

// The field a core message refers to (its first word when that is a key of the table), or "".
std::string fieldOfMessage(io::ProjectKind kind, std::string_view message);

// Runs each section's validate() and maps the messages to their fields. A message that names no
// field of the table is stored under the key "".
std::map<std::string, std::string> validationErrors(const io::Project& project);

// A value as the panel shows it: shortest form with up to 10 significant digits ("1.5e-5").
QString formatValue(double value);
// The tooltip of a field: meaning, symbol, unit, typical range and default.
QString fullTooltip(const ParamMeta& meta);

}  // namespace flexteach::ui
