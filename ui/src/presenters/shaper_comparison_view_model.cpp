#include "flexteach/ui/presenters/shaper_comparison_view_model.hpp"

#include <QObject>
#include <algorithm>
#include "flexteach/ui/plot/plot_palette.hpp"
#include "text.hpp"

namespace flexteach::ui {

namespace {

QString percent(double e) {
  return (e > 0 ? QStringLiteral("+") : QString()) + QString::number(e * 100, 'f', 0) +
         QStringLiteral(" %");
}

}  // namespace

ComparisonTable shaperTable(const pipeline::ShaperComparison& c) {
  ComparisonTable t;
  t.title = QObject::tr(
                "Belt mode %1 Hz, ζ %2; load settling to %3 rad; band: residual below "
                "%4 % of the uncompensated one, K_L error scanned ±%5 %")
                .arg(shortNumber(c.mode_hz, 5), shortNumber(c.mode_zeta, 3),
                     shortNumber(c.params.tolerance), shortNumber(c.params.threshold_ratio * 100),
                     shortNumber(c.params.robustness_range * 100));
  t.headers = {QObject::tr("Method"),
               QObject::tr("Shaper length [ms]"),
               QObject::tr("u constant from [s]"),
               QObject::tr("Load settled [s]"),
               QObject::tr("Residual vibration [rad]"),
               QObject::tr("Peak torque [N·m]"),
               QObject::tr("K_L error band")};
  for (const auto& r : c.rows) {
    QString band = QObject::tr("none");
    if (r.band_low != 0.0 || r.band_high != 0.0) {
      band = percent(r.band_low) + QStringLiteral(" … ") + percent(r.band_high);
      if (r.band_at_range_edge) band += QObject::tr(" (range edge)");
    }
    t.rows.push_back(
        {QString::fromStdString(r.method), shortNumber(r.shaper_duration * 1e3, 3),
         shortNumber(r.reference_end, 5),
         r.settling_time ? shortNumber(*r.settling_time, 5) : QObject::tr("not settled"),
         shortNumber(r.residual_vibration, 3), shortNumber(r.peak_torque, 4), band});
  }
  t.note = QObject::tr(
      "Shapers cancel the belt mode and add only their length, but leave the servo loop's lag; "
      "the feed-forward u = F·r compensates both, at a higher peak torque. The band is the "
      "belt-stiffness error the method tolerates with the shaper and F kept as designed.");
  return t;
}

PlotSpec shaperRobustnessPlot(const pipeline::ShaperComparison& c) {
  static const QColor kColors[] = {palette::kRed,    palette::kBlue,   palette::kGreen,
                                   palette::kOrange, palette::kPurple, palette::kTeal};
  PlotSpec spec;
  spec.x_label = QObject::tr("belt stiffness error K_L (plant / model − 1) [%]");
  PlotPanelSpec ps;
  ps.id = QStringLiteral("residual");
  ps.y_label = QObject::tr("residual vibration [rad]");
  ps.y_short = QStringLiteral("res. [rad]");
  ps.unit = QStringLiteral("rad");
  ps.y_log = true;
  QVector<double> x;
  for (double e : c.errors) x.push_back(100.0 * e);
  for (std::size_t i = 0; i < c.rows.size(); ++i) {
    const auto& row = c.rows[i];
    if (row.residuals.size() != c.errors.size()) continue;
    QVector<double> y;
    for (double v : row.residuals) y.push_back(std::max(v, 1e-300));
    const QString id = QString::fromStdString(row.method);
    const SeriesStyle style{kColors[i % 6], i == 0 ? Qt::DashLine : Qt::SolidLine, 1.6};
    ps.series.push_back({id, id, id, x, y, style});
    spec.legend.push_back({id, id, style, true});
    if (i == 0) {
      QVector<double> thr;
      for (double v : row.residuals) thr.push_back(std::max(v * c.params.threshold_ratio, 1e-300));
      const SeriesStyle dashed{palette::kGrey, Qt::DotLine, 1.4};
      ps.series.push_back({QStringLiteral("threshold"), QStringLiteral("threshold"),
                           QObject::tr("threshold"), x, thr, dashed});
      spec.legend.push_back(
          {QStringLiteral("threshold"),
           QObject::tr("band threshold (%1 × none)").arg(c.params.threshold_ratio, 0, 'g', 3),
           dashed, true});
    }
  }
  spec.panels.push_back(std::move(ps));
  return spec;
}

}  // namespace flexteach::ui
