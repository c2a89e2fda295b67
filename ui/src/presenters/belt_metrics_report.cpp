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

}  // namespace

MetricsReport beltMetricsReport(const pipeline::BeltRun& run) {
  MetricsReport report;
  report.title = QString::fromStdString(run.name);
  const auto& m = run.metrics;
  const auto& model = run.model;
  Builder b(report);

  b.section(QStringLiteral("Model"));
  if (model.has_belt_mode) {
    b.num(QStringLiteral("Belt resonance f"), model.resonance_hz, QStringLiteral("Hz"),
          QStringLiteral("|p| / 2π of the lightly damped pole pair"));
    b.num(QStringLiteral("Belt damping ζ"), model.resonance_zeta, QStringLiteral("1"));
  } else {
    b.add(QStringLiteral("Belt mode"), QStringLiteral("none (all poles real)"), QString());
  }
  int index = 1;
  for (const lti::Complex& p : model.poles) {
    if (p.imag() < 0) continue;
    const bool pair = p.imag() > 0;
    b.add(pair ? QStringLiteral("Poles p%1,%2").arg(index).arg(index + 1)
               : QStringLiteral("Pole p%1").arg(index),
          formatPole(p), QStringLiteral("rad/s"));
    index += pair ? 2 : 1;
  }

  b.section(QStringLiteral("Motion"));
  b.num(QStringLiteral("Move time"), m.move_time, QStringLiteral("s"));
  b.add(QStringLiteral("Samples"), QString::number(m.samples), QString());
  b.num(QStringLiteral("Taught data u min / max"), m.taught_min, QStringLiteral("rad"));
  report.rows.back().value += QStringLiteral(" / ") + formatQuantity(m.taught_max);
  b.num(QStringLiteral("Taught data max |u̇|"), m.taught_max_abs_velocity, QStringLiteral("rad/s"));
  b.num(QStringLiteral("Taught data max |ü|"), m.taught_max_abs_acceleration,
        QStringLiteral("rad/s²"));
  b.num(QStringLiteral("Motor max |θ̇_M|"), m.motor_max_velocity, QStringLiteral("rad/s"));
  b.num(QStringLiteral("Motor max |θ̈_M|"), m.motor_max_abs_acceleration, QStringLiteral("rad/s²"));
  b.num(QStringLiteral("Motor max |τ_M|"), m.motor_max_abs_torque, QStringLiteral("N·m"));

  b.section(QStringLiteral("Velocity spikes θ̇_M − θ̇_L"));
  index = 1;
  for (const analysis::Spike& s : m.spikes) {
    QString where = s.switch_count > 1
                        ? QStringLiteral("switches %1–%2 ms")
                              .arg(formatTimeMs(s.switch_time), formatTimeMs(s.last_switch_time))
                        : QStringLiteral("switch %1 ms").arg(formatTimeMs(s.switch_time));
    QString tip = QStringLiteral("Δa = %1 rad/s², max %2 at %3 ms, min %4 at %5 ms")
                      .arg(formatQuantity(s.delta_a), formatQuantity(s.max), formatTimeMs(s.t_max),
                           formatQuantity(s.min), formatTimeMs(s.t_min));
    if (s.predicted_peak) {
      tip += QStringLiteral("; ideal (J_L/K_L)·ΔA·γ·27e⁻³/6 = %1 rad/s")
                 .arg(formatQuantity(*s.predicted_peak));
    }
    b.add(QStringLiteral("Spike %1 (%2)").arg(index++).arg(where),
          QStringLiteral("%1 rad/s at %2 ms").arg(formatQuantity(s.peak), formatTimeMs(s.t_peak)),
          QString(), tip);
    b.num(QStringLiteral("    peak-to-peak"), s.peak_to_peak, QStringLiteral("rad/s"), tip);
    if (s.predicted_peak) {
      b.num(QStringLiteral("    ideal peak (closed form)"), *s.predicted_peak,
            QStringLiteral("rad/s"), tip);
    }
  }
  if (m.spikes.empty()) b.add(QStringLiteral("Spikes"), QStringLiteral("none"), QString());

  b.section(QStringLiteral("Load"));
  b.num(QStringLiteral("Error at end of motion"), m.load_error_at_end_of_motion,
        QStringLiteral("rad"), QStringLiteral("θ_L − D at the move time"));
  b.num(QStringLiteral("Error at end of run"), m.load_final_error, QStringLiteral("rad"));
  b.num(QStringLiteral("Max |θ_L − r|"), m.load_max_tracking_error_vs_r, QStringLiteral("rad"));
  b.num(QStringLiteral("Max |θ_L − H·r|"), m.load_max_tracking_error_vs_Hr, QStringLiteral("rad"));
  b.num(QStringLiteral("Residual vibration, compensated"), m.residual_vibration_compensated,
        QStringLiteral("rad"), QStringLiteral("belt-mode envelope once u is constant (t_hold)"),
        Severity::kGood);
  b.num(QStringLiteral("Residual vibration, uncompensated"), m.residual_vibration_uncompensated,
        QStringLiteral("rad"), QStringLiteral("the same with u = r"));
  b.num(QStringLiteral("u constant from t_hold"), m.t_hold, QStringLiteral("s"));
  for (const analysis::SettlingTime& s : m.settling) {
    b.add(QStringLiteral("Settling to %1 rad").arg(formatValue(s.tolerance)),
          s.time ? formatQuantity(*s.time) : QStringLiteral("not settled"),
          s.time ? QStringLiteral("s") : QString(),
          QStringLiteral("last time |e_L| exceeds the tolerance (u held up to 5 s)"),
          s.time ? Severity::kInfo : Severity::kWarning);
  }

  b.section(QStringLiteral("Accuracy"));
  b.num(QStringLiteral("Numerical vs analytical θ"), m.numerical_vs_analytical_position,
        QStringLiteral("rad"), QStringLiteral("max |ZOH state space − step-response sum|"));
  b.num(QStringLiteral("Numerical vs analytical θ̇"), m.numerical_vs_analytical_velocity,
        QStringLiteral("rad/s"));
  if (m.compensation_vs_exact) {
    b.num(QStringLiteral("max |u − u_exact|"), *m.compensation_vs_exact, QStringLiteral("rad"));
  }
  b.num(QStringLiteral("Run time"), run.compute_seconds * 1e3, QStringLiteral("ms"));

  b.section(QStringLiteral("Warnings"));
  for (const Warning& w : run.warnings) {
    b.add(QString::fromStdString(w.code), QString::fromStdString(w.message), QString(),
          QString::fromStdString(w.message), Severity::kWarning);
  }
  if (run.warnings.empty()) {
    b.add(QStringLiteral("none"), QString(), QString(), QString(), Severity::kGood);
  }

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
