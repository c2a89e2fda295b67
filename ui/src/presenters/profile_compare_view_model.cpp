#include "flexteach/ui/presenters/profile_compare_view_model.hpp"

#include <QObject>

#include "flexteach/ui/plot/plot_palette.hpp"
#include "plot_series.hpp"
#include "text.hpp"

namespace flexteach::ui {

namespace {

QString sourceText(const std::string& source) {
  if (source == "project") return QObject::tr("the project's j_max");
  if (source == "option") return QObject::tr("as entered");
  if (source == "belt mode") return QObject::tr("one belt-mode period per jerk phase");
  return QObject::tr("4·a_max²/v_max, the belt is overdamped");
}

using plot_series::Group;
using plot_series::panel;
const Group kTrap{"trapezoid", "trapezoid + feed-forward", {palette::kBlue}};
const Group kSCurve{"scurve", "S-curve + feed-forward", {palette::kRed}};
const Group kTrapNone{
    "trapezoid_none", "trapezoid, no compensation", {palette::kBlue, Qt::DashLine, 1.2}};
const Group kSCurveNone{
    "scurve_none", "S-curve, no compensation", {palette::kRed, Qt::DashLine, 1.2}};

}  // namespace

ComparisonTable profileTable(const pipeline::ProfileComparison& c) {
  ComparisonTable t;
  t.title = QObject::tr("S-curve jerk limit j_max = %1 rad/s³ (%2); load settling to %3 rad")
                .arg(shortNumber(c.params.j_max.value_or(0.0), 5), sourceText(c.j_max_source),
                     shortNumber(c.params.tolerance));
  t.headers = {QObject::tr("Profile"),
               QObject::tr("Compensation"),
               QObject::tr("Move time\n[s]"),
               QObject::tr("Load settled\n[s]"),
               QObject::tr("Residual\nvibration [rad]"),
               QObject::tr("Motor spike\n[rad/s]"),
               QObject::tr("Peak torque\n[N·m]"),
               QObject::tr("Taught peak\nvelocity [rad/s]"),
               QObject::tr("Taught peak\nacceleration [rad/s²]")};
  for (const auto& r : c.rows) {
    t.rows.push_back(
        {r.profile == "s-curve" ? QObject::tr("S-curve") : QObject::tr("trapezoid"),
         QString::fromStdString(r.compensation), shortNumber(r.move_time, 5),
         r.settling_time ? shortNumber(*r.settling_time, 5) : QObject::tr("not settled"),
         shortNumber(r.residual_vibration, 3), shortNumber(r.spike_height, 4),
         shortNumber(r.peak_torque, 4), shortNumber(r.taught_peak_velocity, 4),
         shortNumber(r.taught_peak_acceleration, 5)});
  }
  t.note = QObject::tr(
      "The S-curve limits the jerk, so the objective has no acceleration steps: it is longer by "
      "about a_max/j_max but excites the belt less. With the feed-forward u = F·r the vibration "
      "is removed for both; compare what the S-curve still saves in motor spike and peak torque "
      "for its extra time. The motor spike is the largest motor-minus-load velocity over the spike "
      "windows after the acceleration changes.");
  return t;
}

PlotSpec profileComparePlot(const pipeline::ProfileComparison& c) {
  PlotSpec spec;
  spec.x_label = QObject::tr("time t [s]");
  PlotPanelSpec acc = panel("acceleration", QObject::tr("objective acceleration d²r/dt² [rad/s²]"),
                            "d²r/dt² [rad/s²]", "rad/s²");
  PlotPanelSpec torque = panel("torque", QObject::tr("motor torque τ_M [N·m]"), "τ_M [N·m]", "N·m");
  PlotPanelSpec spike =
      panel("spike", QObject::tr("motor spike ω_M − ω_L [rad/s]"), "Δω [rad/s]", "rad/s");
  PlotPanelSpec velocity =
      panel("motor_velocity", QObject::tr("motor velocity ω_M [rad/s]"), "ω_M [rad/s]", "rad/s");
  struct Item {
    const Group& group;
    const pipeline::BeltRun& run;
    bool compensated;
  };
  const Item items[] = {{kTrap, c.trapezoid, true},
                        {kSCurve, c.scurve, true},
                        {kTrapNone, c.trapezoid, false},
                        {kSCurveNone, c.scurve, false}};
  for (const Item& it : items) {
    const QVector<double> t = plot_series::toQVector(it.run.t());
    const pipeline::BeltSeries& s = it.compensated ? it.run.compensated : it.run.uncompensated;
    const QString g = QString::fromLatin1(it.group.id);
    if (it.compensated) {
      acc.series.push_back(
          plot_series::series(it.group, g, QStringLiteral("d²r/dt²"), t, it.run.objective.acc));
    }
    torque.series.push_back(
        plot_series::series(it.group, g, QStringLiteral("τ_M"), t, s.motor_torque));
    spike.series.push_back(
        plot_series::series(it.group, g, QStringLiteral("ω_M − ω_L"), t, s.motor_vel - s.load_vel));
    velocity.series.push_back(
        plot_series::series(it.group, g, QStringLiteral("ω_M"), t, s.motor_vel));
    spec.legend.push_back({g, QObject::tr(it.group.label), it.group.style, it.compensated});
  }
  spec.panels = {std::move(acc), std::move(velocity), std::move(torque), std::move(spike)};
  return spec;
}

}  // namespace flexteach::ui
