#include <cmath>

#include "flexteach/ui/params/param_table.hpp"
#include "flexteach/ui/presenters/belt_view_model.hpp"
#include "metrics_builder.hpp"

namespace flexteach::ui {

QString formatQuantity(double value, int digits) {
  if (std::isnan(value)) return QStringLiteral("—");
  QString s = QString::number(value, 'g', digits);
  s.replace(QLatin1Char('-'), QChar(0x2212));
  return s;
}

QString formatTimeMs(double seconds) { return QString::number(seconds * 1e3, 'f', 2); }

namespace {

using detail::Builder;

QString formatPole(const lti::Complex& p) {
  QString s = formatQuantity(p.real(), 5);
  if (p.imag() != 0.0) {
    s += QStringLiteral(" ± j") + formatQuantity(std::abs(p.imag()), 5);
  }
  return s;
}

void addModelRows(Builder& b, const belt::BeltModel& model) {
  b.section(QStringLiteral("Model"));
  if (model.has_belt_mode) {
    b.num(QStringLiteral("Belt resonance f"), model.resonance_hz, QStringLiteral("Hz"),
          QStringLiteral("Frequency of the belt mode: |p|/2π of the lightly damped pole pair of "
                         "the closed loop."));
    b.num(QStringLiteral("Belt damping ζ"), model.resonance_zeta, QStringLiteral("1"),
          QStringLiteral("Damping ratio of the belt mode, −Re p/|p|."));
  } else {
    b.add(QStringLiteral("Belt mode"), QStringLiteral("none (all poles real)"), QString(),
          QStringLiteral("The closed loop has no lightly damped pole pair."));
  }
  int index = 1;
  for (const lti::Complex& p : model.poles) {
    if (p.imag() < 0) continue;
    const bool pair = p.imag() > 0;
    b.add(pair ? QStringLiteral("Poles p%1,%2").arg(index).arg(index + 1)
               : QStringLiteral("Pole p%1").arg(index),
          formatPole(p), QStringLiteral("rad/s"),
          QStringLiteral("A pole of the closed loop G_L(s) (servo and belt)."));
    index += pair ? 2 : 1;
  }
}

void addMotionRows(Builder& b, const analysis::BeltMetrics& m) {
  b.section(QStringLiteral("Motion"));
  b.num(QStringLiteral("Move time"), m.move_time, QStringLiteral("s"),
        QStringLiteral("Duration of the objective r from start to the target D."));
  b.add(QStringLiteral("Samples"), QString::number(m.samples), QString(),
        QStringLiteral("Servo periods simulated (motion and settle time)."));

  b.section(QStringLiteral("Taught data u"));
  b.num(QStringLiteral("min"), m.taught_min, QStringLiteral("rad"),
        QStringLiteral("Smallest value of the taught data u sent to the drive."));
  b.num(QStringLiteral("max"), m.taught_max, QStringLiteral("rad"),
        QStringLiteral("Largest value of the taught data u sent to the drive."));
  b.num(QStringLiteral("max |du/dt|"), m.taught_max_abs_velocity, QStringLiteral("rad/s"),
        QStringLiteral("Largest speed of the taught data: what the drive's position command "
                       "asks."));
  b.num(QStringLiteral("max |d²u/dt²|"), m.taught_max_abs_acceleration, QStringLiteral("rad/s²"),
        QStringLiteral("Largest acceleration of the taught data."));

  b.section(QStringLiteral("Motor"));
  b.num(QStringLiteral("max |ω_M|"), m.motor_max_velocity, QStringLiteral("rad/s"),
        QStringLiteral("Largest motor speed |dθ_M/dt| in the simulation."));
  b.num(QStringLiteral("max |α_M|"), m.motor_max_abs_acceleration, QStringLiteral("rad/s²"),
        QStringLiteral("Largest motor acceleration |d²θ_M/dt²| in the simulation."));
  b.num(QStringLiteral("max |τ_M|"), m.motor_max_abs_torque, QStringLiteral("N·m"),
        QStringLiteral("Largest motor torque of the servo model in the simulation."));
}

void addSpikeRows(Builder& b, const analysis::BeltMetrics& m) {
  b.section(QStringLiteral("Velocity spikes ω_M − ω_L"));
  int index = 1;
  for (const analysis::Spike& s : m.spikes) {
    const QString switches = s.switch_count > 1
                                 ? QStringLiteral("%1–%2").arg(formatTimeMs(s.switch_time),
                                                               formatTimeMs(s.last_switch_time))
                                 : formatTimeMs(s.switch_time);
    const QString where =
        (s.switch_count > 1 ? QStringLiteral("switches ") : QStringLiteral("switch ")) + switches +
        QStringLiteral(" ms");
    QString tip = QStringLiteral(
                      "Spike %1 of the belt stretch rate after the acceleration %2: Δa = %3 "
                      "rad/s², max %4 rad/s at %5 ms, min %6 rad/s at %7 ms.")
                      .arg(index)
                      .arg(where, formatQuantity(s.delta_a), formatQuantity(s.max),
                           formatTimeMs(s.t_max), formatQuantity(s.min), formatTimeMs(s.t_min));
    if (s.predicted_peak) {
      tip += QStringLiteral(" Ideal peak (J_L/K_L)·ΔA·γ·27e⁻³/6 = %1 rad/s.")
                 .arg(formatQuantity(*s.predicted_peak));
    }
    b.num(QStringLiteral("Spike %1").arg(index++), s.peak, QStringLiteral("rad/s"), tip);
    b.add(QStringLiteral("    at"), formatTimeMs(s.t_peak), QStringLiteral("ms"), tip);
    b.add(s.switch_count > 1 ? QStringLiteral("    after switches")
                             : QStringLiteral("    after switch"),
          switches, QStringLiteral("ms"), tip);
    b.num(QStringLiteral("    peak-to-peak"), s.peak_to_peak, QStringLiteral("rad/s"), tip);
    if (s.predicted_peak) {
      b.num(QStringLiteral("    ideal peak"), *s.predicted_peak, QStringLiteral("rad/s"), tip);
    }
  }
  if (m.spikes.empty()) {
    b.add(QStringLiteral("Spikes"), QStringLiteral("none"), QString(),
          QStringLiteral("No acceleration switch of the objective excites the belt mode."));
  }
}

void addLoadRows(Builder& b, const analysis::BeltMetrics& m) {
  b.section(QStringLiteral("Load"));
  b.num(QStringLiteral("Error at move end"), m.load_error_at_end_of_motion, QStringLiteral("rad"),
        QStringLiteral("θ_L − D at the move time."));
  b.num(QStringLiteral("Error at run end"), m.load_final_error, QStringLiteral("rad"),
        QStringLiteral("θ_L − D at the last simulated sample."));
  b.num(QStringLiteral("Max |θ_L − r|"), m.load_max_tracking_error_vs_r, QStringLiteral("rad"),
        QStringLiteral("Largest distance of the load from the objective r."));
  b.num(QStringLiteral("Max |θ_L − H·r|"), m.load_max_tracking_error_vs_Hr, QStringLiteral("rad"),
        QStringLiteral("Largest distance of the load from the ideal load H·r (what the "
                       "compensation aims at)."));

  b.section(QStringLiteral("Residual vibration"));
  b.num(QStringLiteral("compensated"), m.residual_vibration_compensated, QStringLiteral("rad"),
        QStringLiteral("Envelope of the belt-mode vibration of the load once the taught data u "
                       "is constant (from t_hold), with the feed-forward."),
        Severity::kGood);
  b.num(QStringLiteral("uncompensated"), m.residual_vibration_uncompensated, QStringLiteral("rad"),
        QStringLiteral("The same envelope with u = r (no feed-forward), for comparison."));

  b.section(QStringLiteral("Settling"));
  b.num(QStringLiteral("u constant from"), m.t_hold, QStringLiteral("s"),
        QStringLiteral("t_hold: the time from which the taught data no longer changes."));
  for (const analysis::SettlingTime& s : m.settling) {
    b.add(QStringLiteral("to %1 rad").arg(formatValue(s.tolerance)),
          s.time ? formatQuantity(*s.time) : QStringLiteral("not settled"),
          s.time ? QStringLiteral("s") : QString(),
          QStringLiteral("The last time the load error |θ_L − D| exceeds %1 rad (u held up to "
                         "5 s).")
              .arg(formatValue(s.tolerance)),
          s.time ? Severity::kInfo : Severity::kWarning);
  }
}

void addCheckRows(Builder& b, const pipeline::BeltRun& run) {
  const auto& m = run.metrics;
  b.section(QStringLiteral("Numerical vs analytical"));
  b.num(QStringLiteral("position θ"), m.numerical_vs_analytical_position, QStringLiteral("rad"),
        QStringLiteral("Largest difference of the two independent simulations (ZOH state space "
                       "and the step-response sum) in position."));
  b.num(QStringLiteral("velocity ω"), m.numerical_vs_analytical_velocity, QStringLiteral("rad/s"),
        QStringLiteral("The same for the velocity."));
  if (m.compensation_vs_exact) {
    b.num(QStringLiteral("max |u − u_exact|"), *m.compensation_vs_exact, QStringLiteral("rad"),
          QStringLiteral("Largest difference of the taught data from the exact closed form."));
  }
  b.num(QStringLiteral("Run time"), run.compute_seconds * 1e3, QStringLiteral("ms"),
        QStringLiteral("Wall-clock time of the core's run."));

  b.section(QStringLiteral("Warnings"));
  for (const Warning& w : run.warnings) {
    b.add(QString::fromStdString(w.code), QString::fromStdString(w.message), QString(),
          QString::fromStdString(w.message), Severity::kWarning);
  }
  if (run.warnings.empty()) {
    b.add(QStringLiteral("none"), QString(), QString(), QString(), Severity::kGood);
  }
}

}  // namespace

MetricsReport beltMetricsReport(const pipeline::BeltRun& run) {
  MetricsReport report;
  report.title = QString::fromStdString(run.name);
  const auto& m = run.metrics;
  Builder b(report);
  // Short names, distinct within their section (the dock is narrow: "Residual vibration,
  // compensated" and "…, uncompensated" were both cut to "Residual vibratio…"); the tooltips say
  // it in full.
  addModelRows(b, run.model);
  addMotionRows(b, m);
  addSpikeRows(b, m);
  addLoadRows(b, m);
  addCheckRows(b, run);
  report.summary = QStringLiteral(
                       "move %1 s · %2 spikes · residual %3 rad (uncompensated %4) · "
                       "numeric vs analytic %5 rad · %6 warning(s)")
                       .arg(formatQuantity(m.move_time), QString::number(m.spikes.size()),
                            formatQuantity(m.residual_vibration_compensated, 3),
                            formatQuantity(m.residual_vibration_uncompensated, 3),
                            formatQuantity(m.numerical_vs_analytical_position, 2),
                            QString::number(run.warnings.size()));
  return report;
}

QString metricsText(const MetricsReport& report) {
  QStringList lines;
  if (!report.title.isEmpty()) lines << report.title;
  QString section;
  for (const MetricRow& r : report.rows) {
    if (r.section != section) {
      section = r.section;
      lines << QString() << section;
    }
    QString line = QStringLiteral("  ") + r.name.trimmed();
    if (!r.value.isEmpty()) line += QStringLiteral(" = ") + r.value;
    if (!r.unit.isEmpty() && r.unit != QStringLiteral("1")) line += QLatin1Char(' ') + r.unit;
    lines << line;
  }
  return lines.join(QLatin1Char('\n')) + QLatin1Char('\n');
}

}  // namespace flexteach::ui
