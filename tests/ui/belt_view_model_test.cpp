// The belt preview's plot spec and metrics report, from a hand-made run (no pipeline).
#include <gtest/gtest.h>

#include <set>

#include "flexteach/ui/presenters/belt_view_model.hpp"

namespace flexteach::ui {
namespace {

pipeline::BeltRun smallRun() {
  pipeline::BeltRun run;
  run.name = "test";
  const int n = 5;
  run.objective.T = 0.001;
  run.objective.t = Eigen::VectorXd::LinSpaced(n, 0.0, 0.004);
  run.objective.pos = Eigen::VectorXd::LinSpaced(n, 0.0, 1.0);
  run.objective.vel = Eigen::VectorXd::Constant(n, 2.0);
  run.objective.acc = Eigen::VectorXd::Zero(n);
  run.load_ideal = run.objective.pos;
  for (auto* s : {&run.compensated, &run.uncompensated}) {
    s->u = s->motor_pos = s->load_pos = run.objective.pos;
    s->motor_vel = Eigen::VectorXd::LinSpaced(n, 1.0, 5.0);
    s->load_vel = Eigen::VectorXd::Constant(n, 1.0);
    s->motor_acc = s->load_acc = s->motor_torque = s->load_error = Eigen::VectorXd::Zero(n);
  }
  analysis::Spike spike;
  spike.switch_time = 0.0;
  spike.t_peak = 0.002;
  spike.peak = 2.0;
  spike.predicted_peak = 1.9;
  run.metrics.spikes = {spike};
  run.metrics.settling = {{1e-3, 0.25}, {1e-5, std::nullopt}};
  run.model.has_belt_mode = true;
  run.model.resonance_hz = 389.5;
  run.model.poles = {{-10.0, 0.0}, {-5.0, 2447.0}, {-5.0, -2447.0}, {-900.0, 0.0}};
  run.warnings = {{"motor_torque_limit", "motor torque 1.2 N·m exceeds the limit 1 N·m"}};
  return run;
}

const PlotPanelSpec* panel(const PlotSpec& spec, const QString& id) {
  for (const auto& p : spec.panels) {
    if (p.id == id) return &p;
  }
  return nullptr;
}

TEST(BeltViewModel, PanelsHoldTheRunsSeriesWithUnits) {
  const auto run = smallRun();
  const PlotSpec spec = beltPlotSpec(run);
  for (const QString id :
       {"position", "velocity", "stretch_rate", "acceleration", "load_error", "torque"}) {
    const PlotPanelSpec* p = panel(spec, id);
    ASSERT_NE(p, nullptr) << id.toStdString();
    EXPECT_TRUE(p->y_label.contains('[')) << "no unit on " << id.toStdString();
    for (const auto& s : p->series) EXPECT_EQ(s.x.size(), 5);
  }
  EXPECT_TRUE(spec.x_label.contains("[s]"));
  const PlotPanelSpec* stretch = panel(spec, "stretch_rate");
  EXPECT_EQ(stretch->series.back().y, (QVector<double>{0.0, 1.0, 2.0, 3.0, 4.0}));
  ASSERT_EQ(stretch->markers.size(), 1u);
  EXPECT_EQ(stretch->markers[0].x, 0.002);
  EXPECT_EQ(stretch->markers[0].y, 2.0);
  EXPECT_TRUE(stretch->markers[0].label.contains("+2 rad/s"))
      << stretch->markers[0].label.toStdString();
  EXPECT_TRUE(stretch->markers[0].label.contains("2.0 ms"));
  const PlotPanelSpec* vel = panel(spec, "velocity");
  ASSERT_EQ(vel->markers.size(), 1u);
  EXPECT_EQ(vel->markers[0].y, 3.0);  // on the motor velocity at t_peak
  EXPECT_FALSE(panel(spec, "torque")->visible);
}

// The taught data's velocity and acceleration are plotted (their peaks are in the metrics): u
// of smallRun rises 0.25 rad per 1 ms sample, so Δu/T = 250 rad/s after the first sample and
// Δ²u/T² = 250000 rad/s² at the first step, 0 after. No label uses θ̇, θ̈ or ṙ (their dots are
// lost at axis-label size): ω, α, d/dt.
TEST(BeltViewModel, TaughtVelocityAndAccelerationArePlotted) {
  const PlotSpec spec = beltPlotSpec(smallRun());
  auto find = [&](const QString& panel_id, const QString& id) -> const PlotSeries* {
    for (const auto& s : panel(spec, panel_id)->series) {
      if (s.id == id) return &s;
    }
    return nullptr;
  };
  const PlotSeries* v = find("velocity", "u_vel");
  const PlotSeries* a = find("acceleration", "u_acc");
  ASSERT_NE(v, nullptr);
  ASSERT_NE(a, nullptr);
  EXPECT_EQ(v->group, QStringLiteral("taught"));
  ASSERT_EQ(v->y.size(), 5);
  EXPECT_EQ(v->y[0], 0.0);
  for (int k = 1; k < 5; ++k) EXPECT_NEAR(v->y[k], 250.0, 1e-9) << k;
  EXPECT_NEAR(a->y[1], 250000.0, 1e-6);
  for (int k = 2; k < 5; ++k) EXPECT_NEAR(a->y[k], 0.0, 1e-6) << k;
  for (const auto& p : spec.panels) {
    for (const QString& text : {p.y_label, p.y_short}) {
      for (const char16_t dotted : {u'\u0307', u'\u0308'}) {  // combining dot, diaeresis
        EXPECT_FALSE(text.contains(QChar(dotted))) << text.toStdString();
      }
    }
    for (const auto& s : p.series)
      EXPECT_FALSE(s.name.contains(QChar(u'\u0307'))) << s.name.toStdString();
  }
}

TEST(BeltViewModel, MetricsListSpikesSettlingAndWarnings) {
  const MetricsReport report = beltMetricsReport(smallRun());
  const QString text = metricsText(report);
  EXPECT_TRUE(text.contains("Belt resonance f = 389.5 Hz")) << text.toStdString();
  EXPECT_TRUE(text.contains("Poles p2,3 = −5 ± j2447 rad/s")) << text.toStdString();
  EXPECT_TRUE(text.contains("Spike 1 = 2 rad/s\n  at = 2.00 ms\n  after switch = 0.00 ms"))
      << text.toStdString();
  EXPECT_TRUE(text.contains("ideal peak = 1.9 rad/s"));
  EXPECT_TRUE(text.contains("Settling\n  u constant from = "));
  EXPECT_TRUE(text.contains("  to 1e-5 rad = not settled\n"));
  EXPECT_TRUE(text.contains("Residual vibration\n  compensated = ")) << text.toStdString();
  EXPECT_TRUE(text.contains("motor torque 1.2 N·m exceeds the limit"));
  bool warned = false;
  for (const auto& r : report.rows) warned |= r.severity == Severity::kWarning;
  EXPECT_TRUE(warned);
  // Distinct names within a section, short enough for the dock, a full sentence as tooltip.
  // (An indented row belongs to the row above it: "Spike 2 / peak-to-peak".)
  std::set<QString> seen;
  QString parent;
  for (const auto& r : report.rows) {
    if (r.section == QStringLiteral("Warnings")) continue;
    const bool sub = r.name.startsWith(QLatin1Char(' '));
    if (!sub) parent = r.name;
    const QString key = r.section + QLatin1Char('/') +
                        (sub ? parent + QLatin1Char('/') : QString()) + r.name.trimmed();
    EXPECT_TRUE(seen.insert(key).second) << key.toStdString();
    EXPECT_LE(r.name.trimmed().size(), 26) << r.name.toStdString();
    EXPECT_TRUE(r.tooltip.endsWith(QLatin1Char('.'))) << r.name.toStdString();
  }
  EXPECT_TRUE(report.summary.contains("1 warning"));
}

}  // namespace
}  // namespace flexteach::ui
