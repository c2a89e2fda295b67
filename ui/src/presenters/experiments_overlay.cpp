#include "flexteach/ui/presenters/experiments_overlay.hpp"

#include <array>

#include "flexteach/pipeline/compare_measurement.hpp"
#include "flexteach/pipeline/run_records.hpp"
#include "flexteach/storage/experiment_log.hpp"
#include "flexteach/ui/plot/plot_palette.hpp"

namespace flexteach::ui {

namespace {

// Stored series → the preview panel it belongs in (belt and arm panels; absent ones are skipped).
struct CurvePlace {
  const char* series;
  const char* panel;
  const char* symbol;
};
constexpr std::array kRunCurves{CurvePlace{"comp_motor_pos", "position", "θ_M"},
                                CurvePlace{"comp_load_pos", "position", "θ_L"},
                                CurvePlace{"comp_motor_vel", "velocity", "ω_M"},
                                CurvePlace{"comp_load_vel", "velocity", "ω_L"},
                                CurvePlace{"comp_load_error", "load_error", "e_L"},
                                CurvePlace{"hub", "hub", "θ"},
                                CurvePlace{"hub_vel", "hub_vel", "ω"},
                                CurvePlace{"motor", "motor", "n·θ"},
                                CurvePlace{"tip_forward", "tip", "W/l"}};

// Dashed, distinct from the live run's solid curves.
const std::array<QColor, 6>& kPalette = palette::kExtra;

SeriesStyle style(int index, Qt::PenStyle pen) {
  return {kPalette[static_cast<std::size_t>(index) % kPalette.size()], pen, 1.4};
}

QVector<double> times(const storage::Series& s) {
  QVector<double> t(static_cast<qsizetype>(s.values.size()));
  for (qsizetype k = 0; k < t.size(); ++k) t[k] = s.t0 + static_cast<double>(k) * s.dt;
  return t;
}

const storage::Series* find(const std::vector<storage::Series>& all, const std::string& name) {
  for (const auto& s : all) {
    if (s.name == name) return &s;
  }
  return nullptr;
}

QString g(double v) { return QString::number(v, 'g', 4); }

}  // namespace

QString comparisonText(const pipeline::MeasurementComparison& c) {
  QStringList lines;
  lines << QObject::tr("Measurement #%1 vs run #%2:").arg(c.measurement_id).arg(c.run_id);
  for (const pipeline::ChannelComparison& ch : c.channels) {
    const analysis::ChannelComparison& r = ch.result;
    QString line =
        QObject::tr("%1 vs %2: offset %3 ms%4, RMS error %5 rad (unaligned %6), max %7 rad")
            .arg(QString::fromStdString(ch.channel), QString::fromStdString(ch.simulated))
            .arg(g(r.offset_s * 1e3))
            .arg(r.offset_at_limit ? QObject::tr(" (at the search limit)") : QString())
            .arg(g(r.aligned.rms), g(r.unaligned.rms), g(r.aligned.max));
    if (r.simulated_spike && r.measured_spike) {
      line += QObject::tr(", spike measured %1 rad/s vs simulated %2 rad/s")
                  .arg(g(r.measured_spike->value), g(r.simulated_spike->value));
    }
    lines << line;
  }
  return lines.join(QLatin1Char('\n'));
}

Result<storage::RunRecord> runRecord(const RunOutcome& outcome) {
  if (!outcome.project) return fail(ErrorCode::kInvalidArgument, "the run has no project");
  if (outcome.belt) return pipeline::beltRunRecord(*outcome.project, *outcome.belt);
  if (outcome.arm) return pipeline::armRunRecord(*outcome.project, *outcome.arm);
  if (outcome.multi) return pipeline::multiRunRecord(*outcome.project, *outcome.multi);
  return fail(ErrorCode::kInvalidArgument, "there is no valid run to save");
}

PlotOverlay runOverlay(const storage::RunRecord& run, int index) {
  PlotOverlay o;
  const QString group = QStringLiteral("log%1").arg(run.id);
  o.legend = {group, QStringLiteral("#%1 %2").arg(run.id).arg(QString::fromStdString(run.name)),
              style(index, Qt::DashLine), true};
  for (const CurvePlace& c : kRunCurves) {
    const storage::Series* s = find(run.series, c.series);
    if (!s || s->dt <= 0) continue;
    PlotSeries p;
    p.id = group + QLatin1Char('_') + QLatin1String(c.series);
    p.group = group;
    p.name = QStringLiteral("%1 #%2").arg(QString::fromUtf8(c.symbol)).arg(run.id);
    p.x = times(*s);
    p.y = QVector<double>(s->values.begin(), s->values.end());
    p.style = o.legend.style;
    o.curves.emplace_back(QString::fromLatin1(c.panel), std::move(p));
  }
  return o;
}

PlotOverlay measurementOverlay(const storage::MeasurementRecord& m, int index) {
  PlotOverlay o;
  const QString group = QStringLiteral("meas%1").arg(m.id);
  o.legend = {
      group,
      QStringLiteral("measured #%1 (%2)").arg(m.id).arg(QString::fromStdString(m.source_name)),
      style(index, Qt::DotLine), true};
  o.legend.style.width = 2.0;
  const storage::Series* t = find(m.series, "t");
  if (!t) return o;
  const QVector<double> x(t->values.begin(), t->values.end());
  const struct {
    const char* series;
    std::array<const char*, 2> panels;
    const char* symbol;
  } places[] = {{"motor_pos", {"position", "motor"}, "θ_M meas"},
                {"load_pos", {"position", "tip"}, "θ_L meas"}};
  for (const auto& place : places) {
    const storage::Series* s = find(m.series, place.series);
    if (!s || s->values.size() != t->values.size()) continue;
    for (const char* panel : place.panels) {
      PlotSeries p;
      p.id = group + QLatin1Char('_') + QLatin1String(place.series);
      p.group = group;
      p.name = QString::fromUtf8(place.symbol);
      p.x = x;
      p.y = QVector<double>(s->values.begin(), s->values.end());
      p.style = o.legend.style;
      o.curves.emplace_back(QString::fromLatin1(panel), std::move(p));
    }
  }
  return o;
}

Result<OverlayBundle> loadOverlays(storage::ExperimentLog& log,
                                   const std::vector<std::int64_t>& ids) {
  OverlayBundle bundle;
  int index = 0;
  for (std::int64_t id : ids) {
    auto run = log.loadRun(id, /*with_series=*/true);
    if (!run) return tl::unexpected(run.error());
    bundle.overlays.push_back(runOverlay(*run, index));
    auto latest = log.loadLatestMeasurement(id);
    if (!latest) return tl::unexpected(latest.error());
    if (*latest) {
      const storage::MeasurementRecord* m = &**latest;
      bundle.overlays.push_back(measurementOverlay(*m, index));
      auto compared = pipeline::compareMeasurement(*run, *m);
      const QString text = compared ? comparisonText(*compared)
                                    : QObject::tr("Measurement #%1 not compared: %2")
                                          .arg(m->id)
                                          .arg(QString::fromStdString(compared.error().message));
      bundle.comparison += (bundle.comparison.isEmpty() ? QString() : QStringLiteral("\n")) + text;
    }
    ++index;
  }
  return bundle;
}

}  // namespace flexteach::ui
