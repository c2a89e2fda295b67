#include "flexteach/ui/presenters/multi_view_model.hpp"

#include <QObject>

#include "flexteach/ui/plot/plot_palette.hpp"
#include "metrics_builder.hpp"
#include "plot_series.hpp"

namespace flexteach::ui {

namespace {

using plot_series::panel;

const std::array<QColor, 8>& kAxisColors = palette::kSeries;

PlotSeries axisSeries(const QString& axis, const QString& name, const QVector<double>& t,
                      const Eigen::VectorXd& y, const SeriesStyle& style) {
  return PlotSeries{axis, axis, axis + QStringLiteral(": ") + name, t, plot_series::toQVector(y),
                    style};
}

}  // namespace

PlotSpec multiPlotSpec(const pipeline::MultiRun& run) {
  PlotSpec spec;
  spec.x_label = QObject::tr("time t [s] (all axes start together)");
  PlotPanelSpec taught =
      panel("taught", QObject::tr("taught data u, arm: hub angle θ [rad]"), "u [rad]", "rad");
  PlotPanelSpec error =
      panel("load_error", QObject::tr("load error θ_L − D [rad]"), "θ_L−D [rad]", "rad");
  PlotPanelSpec torque = panel("torque", QObject::tr("motor torque τ_M [N·m]"), "τ_M [N·m]", "N·m");
  PlotPanelSpec spike =
      panel("spike", QObject::tr("motor spike ω_M − ω_L [rad/s]"), "Δω [rad/s]", "rad/s");
  for (std::size_t i = 0; i < run.axes.size(); ++i) {
    const pipeline::AxisRun& a = run.axes[i];
    const QString id = QString::fromStdString(a.name);
    const SeriesStyle style{kAxisColors[i % 8]};
    spec.legend.push_back({id, id, style, true});
    const Eigen::VectorXd* time = a.belt ? &a.belt->t() : (a.arm ? &a.arm->t : nullptr);
    if (!time) continue;
    const Eigen::VectorXd shifted = time->array() + a.time_offset;
    const QVector<double> t = plot_series::toQVector(shifted);
    if (a.belt) {
      const pipeline::BeltSeries& s = a.belt->compensated;
      taught.series.push_back(axisSeries(id, QStringLiteral("u"), t, s.u, style));
      error.series.push_back(axisSeries(id, QStringLiteral("θ_L − D"), t, s.load_error, style));
      torque.series.push_back(axisSeries(id, QStringLiteral("τ_M"), t, s.motor_torque, style));
      spike.series.push_back(
          axisSeries(id, QStringLiteral("ω_M − ω_L"), t, s.motor_vel - s.load_vel, style));
    } else {
      taught.series.push_back(axisSeries(id, QStringLiteral("θ"), t, a.arm->hub, style));
    }
  }
  spec.panels = {std::move(taught), std::move(error), std::move(torque), std::move(spike)};
  return spec;
}

namespace {

const QString kSeconds = QStringLiteral("s"), kRad = QStringLiteral("rad");

void addSynchronisationRows(detail::Builder& b, const pipeline::MultiRun& run) {
  const QString &s = kSeconds, &rad = kRad;
  b.section(QObject::tr("Synchronisation"));
  b.num(QObject::tr("Common move time"), run.move_time, s,
        QObject::tr("Set by the slowest axis; the others are stretched to it within their limits"));
  b.add(QObject::tr("Slowest axis"), QString::fromStdString(run.axes.at(run.slowest_axis).name),
        QString());
  if (run.motion_start > 0) b.num(QObject::tr("Motions start at"), run.motion_start, s);
  if (run.summary.last_settling_time) {
    b.num(QObject::tr("All belt loads settled (1e-4 rad)"), *run.summary.last_settling_time, s);
  } else if (!run.summary.worst_residual_axis.empty()) {
    b.add(QObject::tr("All belt loads settled (1e-4 rad)"), QObject::tr("not within the run"),
          QString(), QString(), Severity::kWarning);
  }
  if (!run.summary.worst_residual_axis.empty()) {
    b.num(QObject::tr("Worst residual vibration"), run.summary.worst_residual_vibration, rad,
          QObject::tr("On axis %1").arg(QString::fromStdString(run.summary.worst_residual_axis)));
    b.num(QObject::tr("Largest peak torque"), run.summary.max_peak_torque, QStringLiteral("N·m"),
          QObject::tr("On axis %1").arg(QString::fromStdString(run.summary.max_peak_torque_axis)));
  }
}

void addAxisRows(detail::Builder& b, const pipeline::AxisRun& a) {
  const QString &s = kSeconds, &rad = kRad;
  const QString name = QString::fromStdString(a.name);
  b.section(
      QObject::tr("Axis %1 (%2)")
          .arg(name, a.kind == io::AxisKind::kArm ? QObject::tr("arm") : QObject::tr("belt")));
  b.num(QObject::tr("Own minimum move time"), a.sync.min_duration, s);
  b.num(QObject::tr("Stretch factor"), a.sync.stretch_factor, QStringLiteral("1"),
        QObject::tr("Common move time / the axis' own minimum"));
  b.num(a.kind == io::AxisKind::kArm ? QObject::tr("Tip v_max used")
                                     : QObject::tr("Cruise velocity used"),
        a.sync.v_max,
        a.kind == io::AxisKind::kArm ? QStringLiteral("m/s") : QStringLiteral("rad/s"));
  if (a.kind == io::AxisKind::kBelt) {
    b.num(QObject::tr("Residual vibration"), a.residual_vibration, rad);
    b.num(QObject::tr("Final load error"), a.final_error, rad);
    b.num(QObject::tr("Peak motor torque"), a.peak_torque, QStringLiteral("N·m"));
    if (a.settling_time) {
      b.num(QObject::tr("Load settled (1e-4 rad)"), *a.settling_time, s);
    } else {
      b.add(QObject::tr("Load settled (1e-4 rad)"), QObject::tr("not within the run"), QString(),
            QString(), Severity::kWarning);
    }
  } else {
    b.num(QObject::tr("Residual tip vibration"), a.residual_vibration, QStringLiteral("1"),
          QObject::tr("Relative to the final tip position"));
  }
}

void addInertiaRows(detail::Builder& b, const QString& name, const pipeline::InertiaStudy& in) {
  const QString& rad = kRad;
  b.section(QObject::tr("Load inertia %1").arg(name));
  b.add(QObject::tr("J_L over the travel"),
        formatQuantity(in.J_L_min) + QStringLiteral(" … ") + formatQuantity(in.J_L_max),
        QStringLiteral("kg·m²"),
        QObject::tr("From the load_inertia_table, the design uses J_L = %1 kg·m²")
            .arg(formatQuantity(in.nominal_J_L)));
  const pipeline::InertiaSample& w = in.worstSample();
  b.num(QObject::tr("Worst residual vibration"), w.residual_vibration, rad,
        QObject::tr("At position %1 rad, J_L = %2 kg·m²")
            .arg(formatQuantity(w.position), formatQuantity(w.J_L)),
        in.all_within ? Severity::kGood : Severity::kWarning);
  b.num(QObject::tr("… at position"), w.position, rad);
  if (in.safe_gamma) {
    b.num(QObject::tr("Safe γ for the whole range"), *in.safe_gamma, QStringLiteral("rad/s"),
          QString::fromStdString(in.safe_gamma_reason),
          *in.safe_gamma >= in.gamma ? Severity::kGood : Severity::kWarning);
  } else if (!in.safe_gamma_searched) {
    b.add(QObject::tr("Safe γ for the whole range"), QObject::tr("not searched"), QString(),
          QObject::tr("A scan of full runs, left out of an edit's re-run: Run → Search Safe γ "
                      "(F6)"));
  } else {
    b.add(QObject::tr("Safe γ for the whole range"), QObject::tr("none"), QString(),
          QString::fromStdString(in.safe_gamma_reason), Severity::kWarning);
  }
}

}  // namespace

MetricsReport multiMetricsReport(const pipeline::MultiRun& run) {
  MetricsReport report;
  report.title = QString::fromStdString(run.name);
  detail::Builder b(report);
  addSynchronisationRows(b, run);
  for (const pipeline::AxisRun& a : run.axes) {
    addAxisRows(b, a);
    if (a.inertia) addInertiaRows(b, QString::fromStdString(a.name), *a.inertia);
  }
  if (!run.warnings.empty()) {
    b.section(QObject::tr("Warnings"));
    for (const auto& w : run.warnings) {
      b.add(QString::fromStdString(w.code), QString::fromStdString(w.message), QString(), QString(),
            Severity::kWarning);
    }
  }
  report.summary =
      QObject::tr("%1 axes, common move %2 s, worst residual %3 rad")
          .arg(run.axes.size())
          .arg(formatQuantity(run.move_time), formatQuantity(run.summary.worst_residual_vibration));
  return report;
}

QStringList axisLabels(const io::Project& project) {
  QStringList labels;
  if (project.kind != io::ProjectKind::kMulti) return labels;
  for (const auto& a : project.multi.axes) {
    labels << QStringLiteral("%1 (%2)").arg(
        QString::fromStdString(a.name),
        a.kind == io::AxisKind::kArm ? QObject::tr("arm") : QObject::tr("belt"));
  }
  return labels;
}

}  // namespace flexteach::ui
