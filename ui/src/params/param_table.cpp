#include "flexteach/ui/params/param_table.hpp"

#include <QLocale>

#include "param_builders.hpp"

namespace flexteach::ui {

namespace detail {

ParamMeta makeNumber(std::string key, QString group, QString name, QString symbol, QString unit,
                     double lo, double hi, double def, QString tooltip,
                     double (*get)(const io::Project&), void (*set)(io::Project&, double)) {
  ParamMeta m;
  m.key = std::move(key);
  m.group = std::move(group);
  m.name = std::move(name);
  m.symbol = std::move(symbol);
  m.unit = std::move(unit);
  m.min = lo;
  m.max = hi;
  m.def = def;
  m.tooltip = std::move(tooltip);
  m.get = get;
  m.set = set;
  return m;
}

}  // namespace detail

const ParamTable& paramTable(io::ProjectKind kind) {
  static const ParamTable belt = detail::makeBeltTable();
  static const ParamTable arm = detail::makeArmTable();
  return kind == io::ProjectKind::kArm ? arm : belt;
}

const ParamMeta* findParam(io::ProjectKind kind, std::string_view key) {
  for (const ParamMeta& m : paramTable(kind)) {
    if (m.key == key) return &m;
  }
  return nullptr;
}

std::string markedField(io::ProjectKind kind, const Error& error) {
  if (kind == io::ProjectKind::kMulti) {
    const auto axis = splitAxisKey(error.field);  // "axes[1].drive.K_L"
    if (!axis) return {};
    const bool shown = findParam(io::ProjectKind::kBelt, axis->key) != nullptr ||
                       findParam(io::ProjectKind::kArm, axis->key) != nullptr;
    return shown ? error.field : std::string();
  }
  return findParam(kind, error.field) ? error.field : std::string();
}

std::map<std::string, std::string> validationErrors(const io::Project& project) {
  std::map<std::string, std::string> errors;
  if (project.kind == io::ProjectKind::kMulti) {
    for (std::size_t i = 0; i < project.multi.axes.size(); ++i) {
      auto single = io::axisProject(project, i);
      if (!single) continue;
      for (auto& [key, message] : validationErrors(*single)) {
        const std::string label =
            "axes[" + std::to_string(i) + "] (" + project.multi.axes[i].name + ")";
        if (key.empty()) {
          errors.emplace("", label + ": " + message);
        } else {
          errors.emplace(axisKeyPrefix(i) + key, message);
        }
      }
    }
    if (errors.empty()) {
      if (auto r = project.multi.validate(); !r) errors.emplace("", r.error().message);
    }
    return errors;
  }
  auto add = [&](const Result<void>& r) {
    if (r) return;
    errors.emplace(markedField(project.kind, r.error()), r.error().message);
  };
  if (project.kind == io::ProjectKind::kArm) {
    add(project.arm.arm.validate());
    add(project.arm.tip_motion.validate());
    add(project.arm.ilt.validate());
  } else {
    add(project.belt.drive.validate());
    add(project.belt.motion.validate());
    add(project.belt.compensation.validate());
  }
  return errors;
}

QString formatValue(double value) {
  if (std::isnan(value)) return QStringLiteral("—");
  QString text;
  for (int digits = 1; digits <= 10; ++digits) {
    text = QString::number(value, 'g', digits);
    if (text.toDouble() == value) break;
  }
  // Plain decimals for ordinary magnitudes ("130", not "1.3e+02").
  const double mag = std::abs(value);
  if (text.contains(QLatin1Char('e')) && mag >= 1e-4 && mag < 1e7) {
    text = QString::number(value, 'f', 12);
    while (text.endsWith(QLatin1Char('0'))) text.chop(1);
    if (text.endsWith(QLatin1Char('.'))) text.chop(1);
  }
  // "1.5e-05" -> "1.5e-5", "7e+10" -> "7e10".
  const qsizetype e = text.indexOf(QLatin1Char('e'));
  if (e >= 0) {
    QString mantissa = text.left(e);
    QString exponent = text.mid(e + 1);
    const bool negative = exponent.startsWith(QLatin1Char('-'));
    if (exponent.startsWith(QLatin1Char('+')) || negative) exponent.remove(0, 1);
    while (exponent.size() > 1 && exponent.startsWith(QLatin1Char('0'))) exponent.remove(0, 1);
    text = mantissa + QLatin1Char('e') + (negative ? QStringLiteral("-") : QString()) + exponent;
  }
  return text;
}

QString fullTooltip(const ParamMeta& meta) {
  QString tip = QStringLiteral("<b>%1</b>").arg(meta.name.toHtmlEscaped());
  if (!meta.symbol.isEmpty()) tip += QStringLiteral(" &nbsp;%1").arg(meta.symbol);
  if (meta.unit != QStringLiteral("—")) tip += QStringLiteral(" [%1]").arg(meta.unit);
  tip += QStringLiteral("<br>") + meta.tooltip.toHtmlEscaped().replace('\n', "<br>");
  if (meta.type != ParamType::kChoice) {
    tip += QStringLiteral("<br><i>Typical range %1 … %2 %3")
               .arg(formatValue(meta.min), formatValue(meta.max), meta.unit);
    if (!std::isnan(meta.def)) tip += QStringLiteral("; default %1").arg(formatValue(meta.def));
    tip += QStringLiteral("</i>");
  }
  tip += QStringLiteral("<br><tt>%1</tt>").arg(QString::fromStdString(meta.key));
  return tip;
}

}  // namespace flexteach::ui
