// What the commissioning report says: gathered from the project, the parameter metadata and the
// presenters' metrics and plot specs (nothing is computed here).
#include <cmath>

#include "flexteach/common/version.hpp"
#include "flexteach/ui/presenters/arm_view_model.hpp"
#include "flexteach/ui/presenters/bode_view_model.hpp"
#include "flexteach/ui/presenters/experiments_presenter.hpp"
#include "flexteach/ui/report/report_writer.hpp"

namespace flexteach::ui {

QString reportParamValue(const ParamMeta& meta, const io::Project& project) {
  const double v = meta.get(project);
  switch (meta.type) {
    case ParamType::kChoice: {
      const auto i = static_cast<qsizetype>(v);
      return i >= 0 && i < meta.choice_labels.size() ? meta.choice_labels[i] : formatValue(v);
    }
    case ParamType::kOptional:
      return std::isnan(v) ? QStringLiteral("not set") : formatValue(v);
    case ParamType::kNumber:
      break;
  }
  return formatValue(v);
}

namespace {

QString defaultText(const ParamMeta& meta) {
  switch (meta.type) {
    case ParamType::kChoice: {
      const auto i = static_cast<qsizetype>(meta.def);
      return i >= 0 && i < meta.choice_labels.size() ? meta.choice_labels[i] : QString();
    }
    case ParamType::kOptional:
      return std::isnan(meta.def) ? QStringLiteral("not set") : formatValue(meta.def);
    case ParamType::kNumber:
      break;
  }
  return formatValue(meta.def);
}

bool isDefault(const ParamMeta& meta, double value) {
  if (std::isnan(meta.def)) return std::isnan(value);
  return value == meta.def;
}

}  // namespace

ReportContent reportContent(const ReportInput& input) {
  ReportContent c;
  const io::Project& p = input.project;
  c.project_name = QString::fromStdString(p.name);
  const QString kind = p.kind == io::ProjectKind::kArm ? QStringLiteral("flexible arm (arm)")
                                                       : QStringLiteral("belt drive (belt)");
  c.info = {
      {QStringLiteral("Project"), c.project_name},
      {QStringLiteral("Kind"), kind},
      {QStringLiteral("Date"), input.created.toUTC().toString(Qt::ISODate)},
      {QStringLiteral("FlexTeach version"), QString::fromLatin1(kVersionString)},
      {QStringLiteral("Project hash"), QString::fromStdString(io::projectHash(p))},
  };
  c.notes = QString::fromStdString(p.notes);

  for (const ParamMeta& meta : paramTable(p.kind)) {
    ReportParamRow row;
    row.group = meta.group;
    row.name = meta.name;
    row.symbol = meta.symbol;
    row.value = reportParamValue(meta, p);
    row.unit = meta.type == ParamType::kChoice || meta.unit == QStringLiteral("1") ||
                       meta.unit == QStringLiteral("—")
                   ? QString()
                   : meta.unit;
    row.def = defaultText(meta);
    row.is_default = isDefault(meta, meta.get(p));
    row.key = QString::fromStdString(meta.key);
    c.params.push_back(std::move(row));
  }

  if (input.run.belt) {
    c.metrics = beltMetricsReport(*input.run.belt);
    c.plots = beltPlotSpec(*input.run.belt);
  } else if (input.run.arm) {
    c.metrics = armMetricsReport(*input.run.arm);
    c.plots = armPlotSpec(*input.run.arm);
  } else {
    c.problem = input.run.error ? QString::fromStdString(input.run.error->message)
                                : QStringLiteral("There is no valid run of this project.");
  }
  if (input.overlays) addOverlays(c.plots, *input.overlays);
  for (auto& panel : c.plots.panels) panel.visible = true;  // the report shows every panel
  c.info.emplace_back(QStringLiteral("Run"),
                      c.metrics.summary.isEmpty() ? c.problem : c.metrics.summary);
  c.comparison = input.comparison;
  c.exports = input.exports;
  c.bode = input.bode;
  return c;
}

std::optional<ReportBode> modelBodePage(const io::Project& project) {
  auto bode = modelBode(project);
  if (!bode) return std::nullopt;
  return ReportBode{QObject::tr("Frequency response of the model"), bode->summary,
                    bodePlotSpec(*bode)};
}

}  // namespace flexteach::ui
