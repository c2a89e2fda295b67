#include "flexteach/ui/presenters/arm_view_model.hpp"
#include "flexteach/ui/plot/plot_palette.hpp"
#include "plot_series.hpp"

#include <cmath>
#include <numbers>

#include "flexteach/ui/params/param_table.hpp"

namespace flexteach::ui {

namespace {

using plot_series::Group;
using plot_series::series;
using plot_series::toQVector;

const Group kTarget{"target", "tip target W_s/l", {palette::kGrey, Qt::DashLine, 1.6}};
const Group kHub{"hub", "hub angle θ", {palette::kBlue, Qt::SolidLine, 1.8}};
const Group kArmMotor{"motor", "motor angle n·θ", {palette::kOrange, Qt::SolidLine, 1.5}};
const Group kForward{"forward", "tip, forward check", {palette::kGreen, Qt::SolidLine, 1.8}};
const Group kRigid{"rigid", "tip, rigid input θ = W_s/l", {palette::kRed, Qt::DashLine, 1.3}};
const Group kEstimate{"estimate", "ILT error estimate", {palette::kPurple, Qt::SolidLine, 1.2}};

}  // namespace

PlotSpec armPlotSpec(const pipeline::ArmRun& run) {
  const QVector<double> t = toQVector(run.t);
  PlotSpec spec;
  spec.x_label = QStringLiteral("time t [s]");
  for (const Group* g : {&kTarget, &kForward, &kRigid, &kHub, &kArmMotor, &kEstimate}) {
    spec.legend.push_back({QString::fromLatin1(g->id), QString::fromUtf8(g->label), g->style});
  }
  PlotPanelSpec tip{"tip", "tip W_s/l [rad]", "rad", {}, {}, true, QStringLiteral("W/l [rad]")};
  tip.series = {series(kRigid, "tip_rigid", "rigid", t, run.tip_rigid),
                series(kTarget, "tip_target", "target", t, run.tip_target),
                series(kForward, "tip_forward", "forward", t, run.tip_forward)};
  PlotPanelSpec hub{"hub", "hub angle θ [rad]", "rad", {}, {}, true, QStringLiteral("θ [rad]")};
  hub.series = {series(kTarget, "hub_target", "target", t, run.tip_target),
                series(kHub, "hub", "θ", t, run.hub)};
  PlotPanelSpec motor{"motor", "motor angle n·θ [rad]",    "rad", {}, {},
                      true,    QStringLiteral("n·θ [rad]")};
  motor.series = {series(kArmMotor, "motor", "n·θ", t, run.motor)};
  PlotPanelSpec vel{"hub_vel", "hub velocity ω [rad/s]",   "rad/s", {}, {},
                    true,      QStringLiteral("ω [rad/s]")};
  vel.series = {series(kHub, "hub_vel", "ω", t, run.hub_vel)};
  PlotPanelSpec acc{"hub_acc", "hub acceleration α [rad/s²]", "rad/s²", {}, {},
                    true,      QStringLiteral("α [rad/s²]")};
  acc.series = {series(kHub, "hub_acc", "α", t, run.hub_acc)};
  PlotPanelSpec err{
      "tip_error", "tip error [rad]", "rad", {}, {}, true, QStringLiteral("e_tip [rad]")};
  err.series = {series(kRigid, "tip_error_rigid", "rigid", t, run.tip_rigid - run.tip_target),
                series(kForward, "tip_error", "forward", t, run.tip_forward - run.tip_target)};
  PlotPanelSpec est{"ilt_error", "ILT error estimate [rad]",  "rad", {}, {},
                    false,       QStringLiteral("est. [rad]")};
  est.series = {series(kEstimate, "hub_error_estimate", "est", t, run.hub_error_estimate)};
  spec.panels = {std::move(tip), std::move(hub), std::move(motor), std::move(vel),
                 std::move(acc), std::move(err), std::move(est)};
  return spec;
}

namespace {

bool isFast(const pipeline::ArmMetrics& m) { return m.method == "residue_series"; }

// The hub inversion's method and its accuracy: the fast path's bound and its cross-check by
// Hosono's FT, or Hosono's own settings and estimate (the general path).
template <typename Add>
void addInversionRows(const pipeline::ArmRun& run, Add& add) {
  const auto& m = run.metrics;
  const QString inv = QStringLiteral("Hub inversion");
  if (isFast(m)) {
    add(inv, QStringLiteral("Method"), QStringLiteral("residue series"), "",
        QStringLiteral("θ = Σ Δa·φ(t − t_j): the residue series over the real zeros of G_tip, "
                       "and an integral along the imaginary axis at the %1 samples next to a "
                       "switch (docs/design.md §9.4).")
            .arg(m.switch_samples),
        Severity::kGood);
    add(inv, QStringLiteral("Zero pairs"), QString::number(m.series_terms), "",
        QStringLiteral("The longest series used; its tail is bounded from the asymptotic zeros."));
    add(inv, QStringLiteral("Error bound"), formatQuantity(m.fast_error_estimate),
        QStringLiteral("rad"),
        QStringLiteral("Tail, rounding and quadrature bound of θ, largest over the samples."),
        m.fast_error_estimate <= run.project.ilt.tolerance ? Severity::kGood : Severity::kWarning);
    add(inv, QStringLiteral("Check vs ILT"), formatQuantity(m.hub_fast_vs_ilt),
        QStringLiteral("rad"),
        QStringLiteral("Largest |θ − θ_Hosono| on %1 samples at least 5 ms from every switch; "
                       "Hosono's own estimate there is %2 rad (its k reaches %3).")
            .arg(m.hub_fast_vs_ilt_points)
            .arg(formatQuantity(m.hub_fast_vs_ilt_ilt_error))
            .arg(m.ilt_k));
  } else {
    add(inv, QStringLiteral("Method"), QStringLiteral("Hosono's FT"), "",
        m.fallback_reason.empty()
            ? QStringLiteral("Hosono's numerical inverse Laplace transform at every sample.")
            : QStringLiteral("The fast path does not apply: %1")
                  .arg(QString::fromStdString(m.fallback_reason)));
    add(inv, QStringLiteral("a, k, m"),
        QStringLiteral("%1, %2, %3").arg(formatQuantity(m.ilt_a)).arg(m.ilt_k).arg(m.ilt_m), "",
        QStringLiteral("Hosono's abscissa a, the terms k and the Euler-averaged terms m used."));
    add(inv, QStringLiteral("Error estimate"), formatQuantity(m.ilt_error_estimate),
        QStringLiteral("rad"),
        QStringLiteral("The method's estimate of its error in the hub angle."),
        m.ilt_tolerance_met ? Severity::kInfo : Severity::kWarning);
    add(inv, QStringLiteral("Tolerance met"),
        m.ilt_tolerance_met ? QStringLiteral("yes") : QStringLiteral("no"), "",
        QStringLiteral("Whether the error estimate is within ilt.tolerance."),
        m.ilt_tolerance_met ? Severity::kInfo : Severity::kWarning);
  }
  add(inv, QStringLiteral("Run time"), formatQuantity(run.compute_seconds * 1e3), "ms",
      QStringLiteral("Wall-clock time of the core's run."));
}

// The tip: the forward check and the residual vibration with the computed and the rigid input.
template <typename Add>
void addTipRows(const pipeline::ArmRun& run, Add& add) {
  const auto& m = run.metrics;
  const QString tip = QStringLiteral("Tip");
  add(tip, QStringLiteral("Forward check"), formatQuantity(m.forward_check_max_error),
      QStringLiteral("of final"),
      QStringLiteral("Largest error of the tip simulated on the modal model with the computed "
                     "hub angle, relative to the final angle."));
  add(tip, QStringLiteral("Residual, computed θ"), formatQuantity(m.compensated_residual_vibration),
      QStringLiteral("of final"),
      QStringLiteral("Residual vibration of the tip with the computed hub angle, relative to the "
                     "final angle."),
      Severity::kGood);
  add(tip, QStringLiteral("Residual, rigid input"),
      formatQuantity(m.rigid_input_residual_vibration), QStringLiteral("of final"),
      QStringLiteral("Residual vibration with the rigid input θ = W_s/l, for comparison."));
}

}  // namespace

QString armMethodNote(const pipeline::ArmRun& run) {
  const auto& m = run.metrics;
  if (isFast(m)) {
    return QObject::tr(
               "Last run: the residue series (%1 zero pairs), the imaginary-axis integral "
               "at %2 samples next to a switch; error bound %3 rad. Hosono's FT with "
               "these settings only checks %4 samples: |difference| %5 rad (k up to %6).")
        .arg(m.series_terms)
        .arg(m.switch_samples)
        .arg(formatQuantity(m.fast_error_estimate, 2))
        .arg(m.hub_fast_vs_ilt_points)
        .arg(formatQuantity(m.hub_fast_vs_ilt, 2))
        .arg(m.ilt_k);
  }
  QString note = QObject::tr(
                     "Last run: Hosono's FT at every sample, k = %1, error estimate %2 rad "
                     "(%3).")
                     .arg(m.ilt_k)
                     .arg(formatQuantity(m.ilt_error_estimate, 2))
                     .arg(m.ilt_tolerance_met ? QObject::tr("tolerance met")
                                              : QObject::tr("tolerance not met"));
  if (!m.fallback_reason.empty()) {
    note += QLatin1Char(' ') + QObject::tr("The fast path does not apply: %1")
                                   .arg(QString::fromStdString(m.fallback_reason));
  }
  return note;
}

MetricsReport armMetricsReport(const pipeline::ArmRun& run) {
  MetricsReport report;
  report.title = QString::fromStdString(run.name);
  const auto& m = run.metrics;
  auto add = [&](const QString& section, const QString& name, const QString& value,
                 const QString& unit, const QString& tooltip, Severity sev = Severity::kInfo) {
    report.rows.push_back({section, name, value, unit, tooltip, sev});
  };
  // Short names, distinct within their section (the dock is narrow), sentences as tooltips.
  const QString model = QStringLiteral("Model");
  for (std::size_t i = 0; i < run.modes.size() && i < 4; ++i) {
    const auto& mode = run.modes[i];
    add(model, QStringLiteral("Mode %1 f").arg(i + 1),
        formatQuantity(mode.omega / (2 * std::numbers::pi)), QStringLiteral("Hz"),
        QStringLiteral("Natural frequency of the arm's bending mode %1 (clamped hub).").arg(i + 1));
    if (mode.zeta > 0) {
      add(model, QStringLiteral("Mode %1 ζ").arg(i + 1), formatQuantity(mode.zeta), "1",
          QStringLiteral("Damping ratio of mode %1.").arg(i + 1));
    }
  }
  for (std::size_t i = 0; i < run.zeros.size() && i < 3; ++i) {
    const QString tip =
        QStringLiteral("Zero pair %1 of G_tip: the real zeros ±σ (positive and negative).")
            .arg(i + 1);
    add(model, QStringLiteral("Zero %1 +σ").arg(i + 1), formatQuantity(run.zeros[i].positive),
        QStringLiteral("1/s"), tip);
    add(model, QStringLiteral("Zero %1 −σ").arg(i + 1), formatQuantity(run.zeros[i].negative),
        QStringLiteral("1/s"), tip);
  }
  add(model, QStringLiteral("Removed RHP poles"), QString::number(run.removed_poles.size()), "",
      QStringLiteral("Right-half-plane poles of the inverse removed for the stable non-causal "
                     "solution."));
  const QString hub = QStringLiteral("Hub angle θ");
  add(hub, QStringLiteral("min"), formatQuantity(m.hub_min), QStringLiteral("rad"),
      QStringLiteral("Smallest hub angle of the computed input."));
  add(hub, QStringLiteral("max"), formatQuantity(m.hub_max), QStringLiteral("rad"),
      QStringLiteral("Largest hub angle of the computed input."));
  add(hub, QStringLiteral("min ω"), formatQuantity(m.hub_min_velocity), QStringLiteral("rad/s"),
      QStringLiteral("Smallest hub velocity dθ/dt."));
  add(hub, QStringLiteral("max ω"), formatQuantity(m.hub_max_velocity), QStringLiteral("rad/s"),
      QStringLiteral("Largest hub velocity dθ/dt."));
  add(hub, QStringLiteral("Swing-back"),
      m.swing_back ? QStringLiteral("yes") : QStringLiteral("no"), "",
      QStringLiteral("Whether the hub first moves against the direction of the move."),
      m.swing_back ? Severity::kWarning : Severity::kInfo);
  add(hub, QStringLiteral("Pre-actuation"), formatQuantity(m.pre_actuation_s), QStringLiteral("s"),
      QStringLiteral("How long before the tip starts the hub must move (non-causal inverse)."));
  add(hub, QStringLiteral("Post-actuation"), formatQuantity(m.post_actuation_s),
      QStringLiteral("s"),
      QStringLiteral("How long after the tip has arrived the hub still moves."));
  addTipRows(run, add);
  addInversionRows(run, add);
  const QString warnings = QStringLiteral("Warnings");
  for (const Warning& w : run.warnings) {
    add(warnings, QString::fromStdString(w.code), QString::fromStdString(w.message), "",
        QString::fromStdString(w.message), Severity::kWarning);
  }
  if (run.warnings.empty()) add(warnings, QStringLiteral("none"), "", "", "", Severity::kGood);
  const QString method = isFast(m) ? QStringLiteral("residue series (%1 zero pairs), bound %2 rad")
                                         .arg(m.series_terms)
                                         .arg(formatQuantity(m.fast_error_estimate, 2))
                                   : QStringLiteral("Hosono k = %1").arg(m.ilt_k);
  report.summary =
      QStringLiteral("arm · %1 · forward check %2 · residual %3 (rigid input %4) · %5 warning(s)")
          .arg(method, formatQuantity(m.forward_check_max_error, 3),
               formatQuantity(m.compensated_residual_vibration, 3),
               formatQuantity(m.rigid_input_residual_vibration, 3),
               QString::number(run.warnings.size()));
  return report;
}

}  // namespace flexteach::ui
