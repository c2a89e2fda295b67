#include "flexteach/ui/presenters/identify_view_model.hpp"

#include <QObject>

#include "flexteach/common/validate.hpp"
#include "flexteach/ui/plot/plot_palette.hpp"
#include "text.hpp"

namespace flexteach::ui {

namespace {

const SeriesStyle kIdentifyMeasured{palette::kGrey, Qt::SolidLine, 2.4};
const SeriesStyle kIdentifyModel{palette::kBlue, Qt::DashLine, 1.6};
const SeriesStyle kResidual[] = {{palette::kGreen, Qt::SolidLine, 1.4},
                                 {palette::kRed, Qt::SolidLine, 1.4}};

}  // namespace

PlotSpec identifyPlotSpec(const pipeline::ModelIdentification& r) {
  PlotSpec spec;
  spec.x_label = QObject::tr("log time t [s]");
  const QVector<double> t = toQVector(r.fit.t);
  PlotPanelSpec residual;
  residual.id = QStringLiteral("residual");
  residual.y_label = QObject::tr("residual measured − model [rad]");
  residual.y_short = QObject::tr("e [rad]");
  residual.unit = QStringLiteral("rad");
  int k = 0;
  for (const auto& c : r.fit.channels) {
    const QString ch = QString::fromStdString(c.channel);
    PlotPanelSpec p;
    p.id = ch;
    p.y_label = QObject::tr("%1 position θ [rad]").arg(ch);
    p.y_short = QObject::tr("θ [rad]");
    p.unit = QStringLiteral("rad");
    p.series.push_back({ch + QStringLiteral("_measured"), QStringLiteral("measured"),
                        QObject::tr("%1 measured").arg(ch), t, toQVector(c.measured),
                        kIdentifyMeasured});
    p.series.push_back({ch + QStringLiteral("_model"), QStringLiteral("model"),
                        QObject::tr("%1 model").arg(ch), t, toQVector(c.model), kIdentifyModel});
    spec.panels.push_back(std::move(p));
    residual.series.push_back({ch + QStringLiteral("_residual"), ch + QStringLiteral(" residual"),
                               QObject::tr("%1 residual").arg(ch), t, toQVector(c.residual),
                               kResidual[k % 2]});
    ++k;
  }
  spec.panels.push_back(std::move(residual));
  spec.legend.push_back(
      {QStringLiteral("measured"), QObject::tr("measured"), kIdentifyMeasured, true});
  spec.legend.push_back(
      {QStringLiteral("model"), QObject::tr("identified model"), kIdentifyModel, true});
  k = 0;
  for (const auto& c : r.fit.channels) {
    const QString ch = QString::fromStdString(c.channel);
    spec.legend.push_back({ch + QStringLiteral(" residual"), QObject::tr("%1 residual").arg(ch),
                           kResidual[k++ % 2], true});
  }
  return spec;
}

QString identifySummary(const pipeline::ModelIdentification& r) {
  const auto& f = r.fit;
  QString s = QObject::tr("Input: %1. Log offset %2 s ± %3 s (%4 samples).")
                  .arg(r.input_from_project ? QObject::tr("the project's taught data")
                                            : QObject::tr("the log's input column"))
                  .arg(numberText(f.offset_s), numberText(f.t_quantile * f.offset_std_error),
                       QString::number(r.T > 0 ? f.offset_s / r.T : 0.0, 'f', 2));
  for (const auto& c : f.channels) {
    s += QObject::tr(" RMS residual %1: %2 rad.")
             .arg(QString::fromStdString(c.channel), numberText(c.rms));
  }
  s += QObject::tr(" Condition number %1, %2 iterations.")
           .arg(QString::number(f.condition_number, 'g', 3))
           .arg(f.iterations);
  for (const auto& w : r.warnings) s += QStringLiteral("\n⚠ ") + QString::fromStdString(w.message);
  return s;
}

}  // namespace flexteach::ui
