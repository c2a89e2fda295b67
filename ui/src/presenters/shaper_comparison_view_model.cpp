#include "flexteach/ui/presenters/shaper_comparison_view_model.hpp"

#include <QObject>

namespace flexteach::ui {

namespace {

QString num(double v, int digits = 4) { return QString::number(v, 'g', digits); }

QString percent(double e) {
  return (e > 0 ? QStringLiteral("+") : QString()) + QString::number(e * 100, 'f', 0) +
         QStringLiteral(" %");
}

}  // namespace

ShaperTable shaperTable(const pipeline::ShaperComparison& c) {
  ShaperTable t;
  t.title = QObject::tr(
                "Belt mode %1 Hz, ζ %2; load settling to %3 rad; band: residual below "
                "%4 % of the uncompensated one, K_L error scanned ±%5 %")
                .arg(num(c.mode_hz, 5), num(c.mode_zeta, 3), num(c.params.tolerance),
                     num(c.params.threshold_ratio * 100), num(c.params.robustness_range * 100));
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
    t.rows.push_back({QString::fromStdString(r.method), num(r.shaper_duration * 1e3, 3),
                      num(r.reference_end, 5),
                      r.settling_time ? num(*r.settling_time, 5) : QObject::tr("not settled"),
                      num(r.residual_vibration, 3), num(r.peak_torque, 4), band});
  }
  t.note = QObject::tr(
      "Shapers cancel the belt mode and add only their length, but leave the servo loop's lag; "
      "the feed-forward u = F·r compensates both, at a higher peak torque. The band is the "
      "belt-stiffness error the method tolerates with the shaper and F kept as designed.");
  return t;
}

QString shaperTableText(const ShaperTable& t) {
  QStringList lines{t.title, t.headers.join(QLatin1Char('\t'))};
  for (const QStringList& r : t.rows) lines << r.join(QLatin1Char('\t'));
  return lines.join(QLatin1Char('\n')) + QLatin1Char('\n');
}

}  // namespace flexteach::ui
