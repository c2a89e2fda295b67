#include <cmath>

#include "flexteach/ui/plot/plot_palette.hpp"
#include "flexteach/ui/presenters/belt_view_model.hpp"
#include "plot_series.hpp"

namespace flexteach::ui {

namespace {

using plot_series::Group;
using plot_series::series;
using plot_series::toQVector;

const Group kObjective{"objective", "objective r", {palette::kGrey, Qt::DashLine, 1.4}};
const Group kTaught{"taught", "taught u", {palette::kOrange, Qt::SolidLine, 1.4}};
const Group kMotor{"motor", "motor θ_M", {palette::kBlue, Qt::SolidLine, 1.8}};
const Group kLoad{"load", "load θ_L", {palette::kGreen, Qt::SolidLine, 1.8}};
const Group kIdeal{"ideal", "ideal H·r", {palette::kPurple, Qt::DotLine, 2.0}};
const Group kMotorUnc{"motor_unc", "motor (u = r)", {palette::kSkyBlue, Qt::DashDotLine, 1.2}};
const Group kLoadUnc{"load_unc", "load (u = r)", {palette::kRed, Qt::DashLine, 1.2}};
const QColor& kSpikeColor = palette::kSignal;

QString spikeLabel(const analysis::Spike& s) {
  return QStringLiteral("%1 rad/s\n@ %2 ms")
      .arg((s.peak >= 0 ? QStringLiteral("+") : QString()) + QString::number(s.peak, 'g', 3),
           QString::number(s.t_peak * 1e3, 'f', 1));
}

// The backward difference (x_k − x_{k−1})/T, 0 at k = 0: the taught data's velocity and
// acceleration as the drive receives them, sample by sample.
Eigen::VectorXd backwardDifference(const Eigen::VectorXd& x, double T) {
  Eigen::VectorXd d = Eigen::VectorXd::Zero(x.size());
  if (x.size() > 1) d.tail(x.size() - 1) = (x.tail(x.size() - 1) - x.head(x.size() - 1)) / T;
  return d;
}

}  // namespace

PlotSpec beltPlotSpec(const pipeline::BeltRun& run) {
  const QVector<double> t = toQVector(run.t());
  const auto& c = run.compensated;
  const auto& u = run.uncompensated;
  const auto& r = run.objective;
  PlotSpec spec;
  spec.x_label = QStringLiteral("time t [s]");
  for (const Group* g : {&kObjective, &kTaught, &kMotor, &kLoad, &kIdeal, &kMotorUnc, &kLoadUnc}) {
    spec.legend.push_back({QString::fromLatin1(g->id), QString::fromUtf8(g->label), g->style});
  }

  PlotPanelSpec pos{"position", "position [rad]", "rad", {}, {}, true, QStringLiteral("θ [rad]")};
  pos.series = {series(kObjective, "r", "r", t, r.pos),
                series(kTaught, "u", "u", t, c.u),
                series(kIdeal, "load_ideal", "H·r", t, run.load_ideal),
                series(kMotorUnc, "motor_pos_unc", "θ_M(unc)", t, u.motor_pos),
                series(kLoadUnc, "load_pos_unc", "θ_L(unc)", t, u.load_pos),
                series(kMotor, "motor_pos", "θ_M", t, c.motor_pos),
                series(kLoad, "load_pos", "θ_L", t, c.load_pos)};

  const double T = r.T > 0 ? r.T : 1.0;
  // Velocities as ω and accelerations as α: the dots of θ̇, θ̈ and ṙ are lost or detached at
  // the axis labels' size.
  PlotPanelSpec vel{"velocity", "velocity [rad/s]",         "rad/s", {}, {},
                    true,       QStringLiteral("ω [rad/s]")};
  const Eigen::VectorXd u_vel = backwardDifference(c.u, T);
  vel.series = {series(kObjective, "r_vel", "dr/dt", t, r.vel),
                series(kTaught, "u_vel", "Δu/T", t, u_vel),
                series(kMotorUnc, "motor_vel_unc", "ω_M(unc)", t, u.motor_vel),
                series(kLoadUnc, "load_vel_unc", "ω_L(unc)", t, u.load_vel),
                series(kLoad, "load_vel", "ω_L", t, c.load_vel),
                series(kMotor, "motor_vel", "ω_M", t, c.motor_vel)};

  PlotPanelSpec stretch{"stretch_rate", "ω_M − ω_L [rad/s]",         "rad/s", {}, {},
                        true,           QStringLiteral("Δω [rad/s]")};
  stretch.series = {series(kMotorUnc, "stretch_rate_unc", "unc", t, u.motor_vel - u.load_vel),
                    series(kMotor, "stretch_rate", "ω_M − ω_L", t, c.motor_vel - c.load_vel)};

  for (const analysis::Spike& s : run.metrics.spikes) {
    const auto k = static_cast<Eigen::Index>(std::llround(s.t_peak / T));
    const double v = (k >= 0 && k < c.motor_vel.size()) ? c.motor_vel[k] : 0.0;
    vel.markers.push_back({s.t_peak, v, spikeLabel(s), kSpikeColor});
    stretch.markers.push_back({s.t_peak, s.peak, spikeLabel(s), kSpikeColor});
  }

  PlotPanelSpec acc{"acceleration", "acceleration [rad/s²]",     "rad/s²", {}, {},
                    true,           QStringLiteral("α [rad/s²]")};
  acc.series = {series(kObjective, "r_acc", "d²r/dt²", t, r.acc),
                series(kTaught, "u_acc", "Δ²u/T²", t, backwardDifference(u_vel, T)),
                series(kMotorUnc, "motor_acc_unc", "α_M(unc)", t, u.motor_acc),
                series(kLoadUnc, "load_acc_unc", "α_L(unc)", t, u.load_acc),
                series(kLoad, "load_acc", "α_L", t, c.load_acc),
                series(kMotor, "motor_acc", "α_M", t, c.motor_acc)};

  PlotPanelSpec err{"load_error", "load error θ_L − D [rad]", "rad", {}, {},
                    true,         QStringLiteral("e_L [rad]")};
  err.series = {series(kLoadUnc, "load_error_unc", "e_L(unc)", t, u.load_error),
                series(kLoad, "load_error", "e_L", t, c.load_error)};

  PlotPanelSpec torque{"torque", "motor torque τ_M [N·m]",   "N·m", {}, {},
                       false,    QStringLiteral("τ_M [N·m]")};
  torque.series = {series(kMotorUnc, "motor_torque_unc", "τ_M(unc)", t, u.motor_torque),
                   series(kMotor, "motor_torque", "τ_M", t, c.motor_torque)};

  spec.panels = {std::move(pos), std::move(vel), std::move(stretch),
                 std::move(acc), std::move(err), std::move(torque)};
  return spec;
}

}  // namespace flexteach::ui
