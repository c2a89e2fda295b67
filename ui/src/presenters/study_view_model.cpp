#include "flexteach/ui/presenters/study_view_model.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include <QObject>

#include "flexteach/common/validate.hpp"
#include "flexteach/ui/plot/plot_palette.hpp"
#include "text.hpp"

namespace flexteach::ui {

namespace {

const SeriesStyle kCurve{palette::kBlue, Qt::SolidLine, 1.8};
const SeriesStyle kMotorCurve{palette::kGreen, Qt::DashLine, 1.6};
const SeriesStyle kUncomp{palette::kRed, Qt::DashLine, 1.4};
const SeriesStyle kLimit{palette::kSignal, Qt::DashDotLine, 1.4};
const QColor& kChosen = palette::kOrange;
const QColor& kProject = palette::kGrey;
const QColor kExtra[] = {palette::kExtra[0], palette::kExtra[1], palette::kExtra[2],
                         palette::kExtra[3]};

QString fmt(double x, int digits = 3) { return QString::number(x, 'g', digits); }

// Log axes cannot show 0: values are floored at a tiny positive number.
double positive(double x) { return std::max(x, 1e-300); }

PlotSeries line(QString id, QString group, QString name, QVector<double> x, QVector<double> y,
                SeriesStyle style) {
  return PlotSeries{std::move(id), std::move(group), std::move(name),
                    std::move(x),  std::move(y),     style};
}

PlotSeries limitLine(double x0, double x1, double value) {
  return line(QStringLiteral("limit"), QStringLiteral("limits"), QObject::tr("limit"), {x0, x1},
              {value, value}, kLimit);
}

std::vector<pipeline::TunePoint> byGamma(const pipeline::TuneResult& r) {
  std::vector<pipeline::TunePoint> all = r.scan;
  all.insert(all.end(), r.refinement.begin(), r.refinement.end());
  std::sort(all.begin(), all.end(), [](const auto& a, const auto& b) { return a.gamma < b.gamma; });
  return all;
}

}  // namespace

namespace {

using TuneGet = double (*)(const pipeline::TunePoint&);
struct TuneCurve {
  const char* id;
  QString name;
  TuneGet get;
  SeriesStyle style;
};
struct TunePanelDef {
  QString id, label, unit, y_short;
  std::vector<TuneCurve> curves;
  std::optional<double> limit;
  bool y_log = true;
};

// The panels of the γ study: one quantity each, against γ, with its limit.
std::vector<TunePanelDef> tunePanelDefs(const pipeline::TuneResult& r) {
  using P = pipeline::TunePoint;
  std::vector<TunePanelDef> d;
  // Settling: a point that never settles is left out of the curve (NaN breaks the line).
  d.push_back({QStringLiteral("settling"),
               QObject::tr("load settling time [s]"),
               QStringLiteral("s"),
               QStringLiteral("t_s [s]"),
               {{"settling", QObject::tr("settling time"),
                 [](const P& p) {
                   return p.settling_time.value_or(std::numeric_limits<double>::quiet_NaN());
                 },
                 kCurve}},
               std::nullopt,
               false});
  d.push_back(
      {QStringLiteral("torque"),
       QObject::tr("peak motor torque [N·m]"),
       QStringLiteral("N·m"),
       QStringLiteral("τ [N·m]"),
       {{"torque", QObject::tr("peak torque"), [](const P& p) { return p.peak_torque; }, kCurve}},
       r.limits.torque});
  if (r.limits.torque_rate) {
    d.push_back({QStringLiteral("torque_rate"),
                 QObject::tr("peak torque rate [N·m/s]"),
                 QStringLiteral("N·m/s"),
                 QStringLiteral("τ̇ [N·m/s]"),
                 {{"torque_rate", QObject::tr("torque rate"),
                   [](const P& p) { return p.peak_torque_rate; }, kCurve}},
                 r.limits.torque_rate});
  }
  d.push_back({QStringLiteral("velocity"),
               QObject::tr("peak velocity [rad/s]"),
               QStringLiteral("rad/s"),
               QStringLiteral("v [rad/s]"),
               {{"taught_vel", QObject::tr("taught u̇"),
                 [](const P& p) { return p.taught_peak_velocity; }, kCurve},
                {"motor_vel", QObject::tr("motor ω_M"),
                 [](const P& p) { return p.motor_peak_velocity; }, kMotorCurve}},
               r.limits.velocity});
  d.push_back({QStringLiteral("acceleration"),
               QObject::tr("peak acceleration [rad/s²]"),
               QStringLiteral("rad/s²"),
               QStringLiteral("a [rad/s²]"),
               {{"taught_acc", QObject::tr("taught ü"),
                 [](const P& p) { return p.taught_peak_acceleration; }, kCurve},
                {"motor_acc", QObject::tr("motor α_M"),
                 [](const P& p) { return p.motor_peak_acceleration; }, kMotorCurve}},
               r.limits.acceleration});
  d.push_back(
      {QStringLiteral("spike"),
       QObject::tr("velocity spike [rad/s]"),
       QStringLiteral("rad/s"),
       QStringLiteral("spike [rad/s]"),
       {{"spike", QObject::tr("spike height"), [](const P& p) { return p.spike_height; }, kCurve}},
       r.limits.spike});
  return d;
}

// Draws the panels of one study: the points sorted by γ, the project's and the recommended point
// marked on each panel's first curve.
class TunePanels {
 public:
  TunePanels(const pipeline::TuneResult& r, std::optional<double> project_gamma)
      : r_(r), project_gamma_(project_gamma), pts_(byGamma(r)) {
    for (const auto& p : pts_) g_.push_back(p.gamma);
  }
  [[nodiscard]] bool empty() const { return pts_.empty(); }

  [[nodiscard]] PlotPanelSpec make(const TunePanelDef& d) const {
    PlotPanelSpec ps;
    ps.id = d.id;
    ps.y_label = d.label;
    ps.unit = d.unit;
    ps.y_short = d.y_short;
    ps.y_log = d.y_log;
    for (const auto& c : d.curves) {
      QVector<double> y;
      for (const auto& p : pts_) y.push_back(d.y_log ? positive(c.get(p)) : c.get(p));
      // Grouped by style, so the legend has one entry per colour (toggling it hides them all).
      const QString group =
          c.style.color == kMotorCurve.color ? QStringLiteral("motor") : QStringLiteral("study");
      ps.series.push_back(
          line(QString::fromLatin1(c.id), group, c.name, g_, std::move(y), c.style));
    }
    if (d.limit) ps.series.push_back(limitLine(g_.front(), g_.back(), *d.limit));
    const bool moved = project_gamma_ && r_.project_point && !isNow(r_.project_point->gamma);
    if (r_.project_point) {
      mark(ps, d, *r_.project_point, moved ? QObject::tr("study start") : QObject::tr("project"),
           kProject);
    }
    if (r_.recommended) {
      mark(ps, d, *r_.recommended,
           moved && isNow(r_.recommended->gamma) ? QObject::tr("applied = recommended")
                                                 : QObject::tr("recommended"),
           kChosen);
    }
    return ps;
  }

 private:
  // Equal to the shown digits: the applied recommendation is rounded (kShownGammaDigits).
  [[nodiscard]] bool isNow(double gamma) const {
    return project_gamma_ && std::abs(*project_gamma_ - gamma) <= 1e-3 * std::abs(gamma);
  }
  static void mark(PlotPanelSpec& ps, const TunePanelDef& d, const pipeline::TunePoint& p,
                   const QString& what, const QColor& color) {
    const double y = d.curves.front().get(p);
    ps.markers.push_back({p.gamma, d.y_log ? positive(y) : y,
                          what + QStringLiteral(" γ = ") + fmt(p.gamma, 4), color});
  }

  const pipeline::TuneResult& r_;
  std::optional<double> project_gamma_;
  std::vector<pipeline::TunePoint> pts_;
  QVector<double> g_;
};

}  // namespace

PlotSpec tunePlotSpec(const pipeline::TuneResult& r, std::optional<double> project_gamma) {
  PlotSpec spec;
  spec.x_label = QObject::tr("filter pole γ [rad/s]");
  spec.x_log = true;
  const TunePanels panels(r, project_gamma);
  if (panels.empty()) return spec;
  for (const TunePanelDef& d : tunePanelDefs(r)) spec.panels.push_back(panels.make(d));
  spec.legend = {{QStringLiteral("study"), QObject::tr("each panel's quantity"), kCurve, true},
                 {QStringLiteral("motor"), QObject::tr("motor (simulated)"), kMotorCurve, true},
                 {QStringLiteral("limits"), QObject::tr("limits"), kLimit, true}};
  return spec;
}

QString tuneSummary(const pipeline::TuneResult& r, const pipeline::MaxLimitsResult* max) {
  QString s;
  auto point = [](const pipeline::TunePoint& p) {
    return QObject::tr(
               "γ = %1 rad/s: settles in %2 s, peak torque %3 N·m, taught %4 rad/s and "
               "%5 rad/s², spike %6 rad/s")
        .arg(fmt(p.gamma, 4),
             p.settling_time ? fmt(*p.settling_time, 4) : QObject::tr("(not settled)"),
             fmt(p.peak_torque), fmt(p.taught_peak_velocity), fmt(p.taught_peak_acceleration),
             fmt(p.spike_height));
  };
  if (r.recommended) {
    s += QObject::tr("Recommended ") + point(*r.recommended) + QStringLiteral(".\n");
  } else {
    s += QObject::tr("No γ fits. ");
  }
  s += QString::fromStdString(r.reason) + QStringLiteral(".");
  if (r.project_point) {
    s += QStringLiteral("\n") + QObject::tr("Project ") + point(*r.project_point) +
         (r.project_point->feasible()
              ? QStringLiteral(".")
              : QObject::tr(" — breaks: %1.")
                    .arg(QString::fromStdString(r.project_point->violations.front())));
  }
  if (max) {
    auto lim = [](const std::optional<double>& x, bool unbounded) {
      if (!x) return QObject::tr("none fits");
      return fmt(*x, 4) + (unbounded ? QObject::tr(" or more") : QString());
    };
    s += QStringLiteral("\n") + QObject::tr(
                                    "At γ = %1 rad/s the limits still hold up to a_max = "
                                    "%2 rad/s² and v_max = %3 rad/s.")
                                    .arg(fmt(max->gamma, 4),
                                         lim(max->max_a_max, max->a_max_unbounded),
                                         lim(max->max_v_max, max->v_max_unbounded));
  }
  s += QStringLiteral("\n") + QObject::tr("%1 simulated runs, settling tolerance %2 rad.")
                                  .arg(r.scan.size() + r.refinement.size() + 1)
                                  .arg(numberText(r.params.tolerance));
  return s;
}

PlotSpec robustnessPlotSpec(const pipeline::RobustnessResult& r) {
  PlotSpec spec;
  const auto& grid = r.params.grid;
  if (grid.empty() || r.grid.empty()) return spec;
  const QString p0 = QString::fromLatin1(pipeline::plantParamName(grid[0]).data());
  spec.x_label = QObject::tr("error of %1 (plant / model − 1) [%]").arg(p0);
  const int m = r.params.points;
  // Curves: one per value of the second parameter (at most 5 of them, evenly picked).
  std::vector<int> rows = {0};
  if (grid.size() == 2) {
    rows.clear();
    const int k = std::min(m, 5);
    for (int i = 0; i < k; ++i) rows.push_back(i * (m - 1) / std::max(1, k - 1));
  }
  auto at = [&](int row, int j) -> const pipeline::RobustnessSample& {
    return grid.size() == 2 ? r.grid[static_cast<std::size_t>(j * m + row)]
                            : r.grid[static_cast<std::size_t>(j)];
  };
  PlotPanelSpec res, fin, spk;
  res.id = QStringLiteral("residual");
  res.y_label = QObject::tr("residual vibration [rad]");
  res.y_short = QStringLiteral("res. [rad]");
  res.unit = QStringLiteral("rad");
  res.y_log = true;
  fin.id = QStringLiteral("final_error");
  fin.y_label = QObject::tr("error at the run's end θ_L − D [rad]");
  fin.y_short = QStringLiteral("e [rad]");
  fin.unit = QStringLiteral("rad");
  spk.id = QStringLiteral("spike");
  spk.y_label = QObject::tr("velocity spike [rad/s]");
  spk.y_short = QStringLiteral("spike [rad/s]");
  spk.unit = QStringLiteral("rad/s");
  for (std::size_t c = 0; c < rows.size(); ++c) {
    QVector<double> x, yr, yt, yf, ys;
    for (int j = 0; j < m; ++j) {
      const auto& s = at(rows[c], j);
      x.push_back(100.0 * s.errors[0]);
      yr.push_back(positive(s.residual_vibration));
      yt.push_back(positive(r.params.threshold_ratio * s.residual_vibration_uncompensated));
      yf.push_back(s.final_error);
      ys.push_back(s.spike_height);
    }
    SeriesStyle style = c == 0 ? kCurve : SeriesStyle{kExtra[(c - 1) % 4], Qt::SolidLine, 1.6};
    QString name = QObject::tr("feed-forward");
    QString group = QStringLiteral("ff");
    if (grid.size() == 2) {
      const double e1 = at(rows[c], 0).errors[1];
      name = QStringLiteral("%1 %2 %").arg(
          QString::fromLatin1(pipeline::plantParamName(grid[1]).data()), fmt(100.0 * e1));
      group = QStringLiteral("ff%1").arg(c);
      spec.legend.push_back({group, name, style, true});
    }
    res.series.push_back(line(group, group, name, x, yr, style));
    fin.series.push_back(line(group, group, name, x, yf, style));
    spk.series.push_back(line(group, group, name, x, ys, style));
    if (c == 0) {
      res.series.push_back(line(QStringLiteral("threshold"), QStringLiteral("threshold"),
                                QObject::tr("threshold"), x, yt, kUncomp));
    }
  }
  if (r.band && r.band->low && r.band->high) {
    for (double e : {*r.band->low, *r.band->high}) {
      const double y =
          positive(r.nominal.residual_vibration_uncompensated * r.params.threshold_ratio);
      res.markers.push_back(
          {100.0 * e, y, QObject::tr("band edge %1 %").arg(fmt(100.0 * e)), kChosen});
    }
  }
  spec.panels = {std::move(res), std::move(fin), std::move(spk)};
  if (grid.size() == 1) {
    spec.legend.push_back(
        {QStringLiteral("ff"), QObject::tr("feed-forward on the plant"), kCurve, true});
  }
  spec.legend.push_back(
      {QStringLiteral("threshold"),
       QObject::tr("threshold: %1 × uncompensated").arg(fmt(r.params.threshold_ratio)), kUncomp,
       true});
  return spec;
}

PlotSpec monteCarloPlotSpec(const pipeline::RobustnessResult& r) {
  PlotSpec spec;
  if (r.monte_carlo.empty()) return spec;
  spec.x_label = QObject::tr("residual vibration [rad]");
  spec.x_log = true;
  std::vector<double> v;
  for (const auto& s : r.monte_carlo) v.push_back(positive(s.residual_vibration));
  std::sort(v.begin(), v.end());
  QVector<double> x, y;
  for (std::size_t i = 0; i < v.size(); ++i) {
    x.push_back(v[i]);
    y.push_back(100.0 * static_cast<double>(i + 1) / static_cast<double>(v.size()));
  }
  PlotPanelSpec ps;
  ps.id = QStringLiteral("distribution");
  ps.y_label = QObject::tr("plants at or below [%]");
  ps.y_short = QStringLiteral("[%]");
  ps.unit = QStringLiteral("%");
  ps.series.push_back(
      line(QStringLiteral("mc"), QStringLiteral("mc"), QObject::tr("Monte Carlo"), x, y, kCurve));
  const double thr =
      positive(r.params.threshold_ratio * r.nominal.residual_vibration_uncompensated);
  ps.series.push_back(line(QStringLiteral("threshold"), QStringLiteral("threshold"),
                           QObject::tr("threshold"), {thr, thr}, {0.0, 100.0}, kUncomp));
  ps.markers.push_back(
      {r.mc_residual.p95, 95.0, QObject::tr("95 %: %1 rad").arg(fmt(r.mc_residual.p95)), kChosen});
  spec.panels.push_back(std::move(ps));
  spec.legend = {
      {QStringLiteral("mc"),
       QObject::tr("%1 plants, ±%2 %").arg(r.monte_carlo.size()).arg(fmt(100.0 * r.params.spread)),
       kCurve, true},
      {QStringLiteral("threshold"), QObject::tr("threshold (nominal plant)"), kUncomp, true}};
  return spec;
}

QString robustnessSummary(const pipeline::RobustnessResult& r) {
  QString s =
      QObject::tr(
          "Nominal plant: residual vibration %1 rad (uncompensated %2 rad), final "
          "error %3 rad, spike %4 rad/s.")
          .arg(fmt(r.nominal.residual_vibration), fmt(r.nominal.residual_vibration_uncompensated),
               fmt(r.nominal.final_error), fmt(r.nominal.spike_height));
  s += QStringLiteral("\n") +
       QObject::tr(
           "The final error is the load's error at the run's end, t = %1 s (settle time "
           "%2 s after the move). On a plant unlike the model the load is then still "
           "creeping towards D without oscillating (the servo loop's aperiodic response "
           "is no longer cancelled), so it shrinks with a longer settle time; the "
           "residual vibration is the belt mode's amplitude only.")
           .arg(fmt(r.end_time, 4), fmt(r.settle_time, 4));
  if (r.band) {
    const QString p0 = QString::fromLatin1(pipeline::plantParamName(r.params.grid[0]).data());
    if (r.band->low && r.band->high) {
      s += QStringLiteral("\n") +
           QObject::tr(
               "The residual vibration stays below %1 × the uncompensated one for %2 "
               "errors from %3 %%4 to %5 %%6.")
               .arg(fmt(r.params.threshold_ratio), p0, fmt(100.0 * *r.band->low),
                    r.band->low_at_edge ? QObject::tr(" (range edge)") : QString(),
                    fmt(100.0 * *r.band->high),
                    r.band->high_at_edge ? QObject::tr(" (range edge)") : QString());
    } else {
      s += QStringLiteral("\n") + QObject::tr("Even the nominal plant is above the threshold.");
    }
  }
  if (!r.monte_carlo.empty()) {
    s += QStringLiteral("\n") +
         QObject::tr(
             "Monte Carlo (%1 plants, ±%2 %, seed %3): residual vibration median %4, "
             "95 % %5, max %6 rad; %7 % of the plants within the threshold.")
             .arg(r.monte_carlo.size())
             .arg(fmt(100.0 * r.params.spread))
             .arg(r.params.seed)
             .arg(fmt(r.mc_residual.p50), fmt(r.mc_residual.p95), fmt(r.mc_residual.max),
                  fmt(100.0 * r.mc_fraction_within));
  }
  return s;
}

}  // namespace flexteach::ui
