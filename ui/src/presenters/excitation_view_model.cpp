#include "flexteach/ui/presenters/excitation_view_model.hpp"

#include <QObject>
#include <algorithm>
#include <cmath>

#include "flexteach/common/validate.hpp"
#include "flexteach/ui/plot/plot_palette.hpp"
#include "text.hpp"

namespace flexteach::ui {

namespace {

const SeriesStyle kCommand{palette::kGrey, Qt::SolidLine, 1.2};
const SeriesStyle kExcitationMotor{palette::kBlue, Qt::SolidLine, 1.2};
const SeriesStyle kExcitationLoad{palette::kRed, Qt::SolidLine, 1.2};
const SeriesStyle kSpectrum{palette::kGreen, Qt::SolidLine, 1.4};
const QColor& kBand = palette::kResonance;

// At most ~20000 points per curve: a long excitation is decimated for the preview only.
QVector<double> decimated(const Eigen::VectorXd& v, Eigen::Index step) {
  QVector<double> out;
  out.reserve(static_cast<qsizetype>(v.size() / step + 1));
  for (Eigen::Index i = 0; i < v.size(); i += step) out.push_back(v[i]);
  return out;
}

}  // namespace

PlotSpec excitationSignalSpec(const pipeline::ExcitationRun& run) {
  PlotSpec spec;
  spec.x_label = QObject::tr("time t [s]");
  const Eigen::Index n = run.u.size();
  const Eigen::Index step = std::max<Eigen::Index>(1, n / 20000);
  QVector<double> t;
  for (Eigen::Index i = 0; i < n; i += step) t.push_back(static_cast<double>(i) * run.T);
  const double start = run.section.start_position;
  PlotPanelSpec p;
  p.id = QStringLiteral("position");
  p.y_label = QObject::tr("position − start [rad]");
  p.y_short = QObject::tr("θ [rad]");
  p.unit = QStringLiteral("rad");
  const Eigen::VectorXd shift = Eigen::VectorXd::Constant(n, start);
  p.series.push_back({QStringLiteral("u"), QStringLiteral("u"), QObject::tr("u − start"), t,
                      decimated(run.u - shift, step), kCommand});
  if (run.motor_pos.size() == n) {
    p.series.push_back({QStringLiteral("motor"), QStringLiteral("motor"),
                        QObject::tr("θ_M − start (simulated)"), t,
                        decimated(run.motor_pos - shift, step), kExcitationMotor});
  }
  if (run.load_pos.size() == n) {
    p.series.push_back({QStringLiteral("load"), QStringLiteral("load"),
                        QObject::tr("θ_L − start (simulated)"), t,
                        decimated(run.load_pos - shift, step), kExcitationLoad});
  }
  spec.panels.push_back(std::move(p));
  spec.legend = {
      {QStringLiteral("u"), QObject::tr("taught data u"), kCommand, true},
      {QStringLiteral("motor"), QObject::tr("motor (simulated)"), kExcitationMotor, true},
      {QStringLiteral("load"), QObject::tr("load (simulated)"), kExcitationLoad, true}};
  return spec;
}

PlotSpec excitationSpectrumSpec(const pipeline::ExcitationRun& run) {
  PlotSpec spec;
  spec.x_label = QObject::tr("frequency f [Hz]");
  spec.x_log = true;
  const auto& s = run.design.spectrum;
  const double peak = s.amplitude.size() > 0 ? s.amplitude.maxCoeff() : 0.0;
  QVector<double> f, a;
  for (Eigen::Index i = 1; i < s.f_hz.size(); ++i) {  // no DC on a log axis
    // Lines below 1e-6 of the peak are numerical zeros (multisine: off the excited lines).
    if (!(s.amplitude[i] > 1e-6 * peak)) continue;
    f.push_back(s.f_hz[i]);
    a.push_back(s.amplitude[i]);
  }
  PlotPanelSpec p;
  p.id = QStringLiteral("spectrum");
  p.y_label = QObject::tr("amplitude |E(f)| [rad]");
  p.y_short = QObject::tr("|E| [rad]");
  p.unit = QStringLiteral("rad");
  p.y_log = true;
  p.series.push_back({QStringLiteral("spectrum"), QStringLiteral("spectrum"),
                      QObject::tr("amplitude spectrum"), f, a, kSpectrum});
  spec.panels.push_back(std::move(p));
  spec.legend = {
      {QStringLiteral("spectrum"), QObject::tr("amplitude spectrum of e"), kSpectrum, true}};
  // One label, at the low end (a label at the high end would start at the plot's right edge).
  spec.vlines = {{run.section.f_low_hz,
                  QObject::tr("band %1 … %2 Hz")
                      .arg(numberText(run.section.f_low_hz), numberText(run.section.f_high_hz)),
                  kBand, Qt::DashLine},
                 {run.section.f_high_hz, QString(), kBand, Qt::DashLine}};
  return spec;
}

std::vector<ExcitationLimitRow> excitationLimitRows(const pipeline::ExcitationRun& run) {
  const auto& lim = run.project.belt.motion.motor_limits;
  const auto& pk = run.peaks;
  const std::string& bind = run.design.binding_limit;
  auto row = [&](const QString& q, const QString& unit, double peak, std::optional<double> limit,
                 const char* key) {
    ExcitationLimitRow r{q, unit, peak, limit, 0.0, false};
    if (limit && *limit > 0) r.ratio = peak / *limit;
    r.binding = !bind.empty() && bind == std::string("motor_limits.") + key;
    return r;
  };
  std::vector<ExcitationLimitRow> rows = {
      row(QObject::tr("commanded velocity"), QStringLiteral("rad/s"), pk.command_velocity,
          lim.velocity, "velocity"),
      row(QObject::tr("motor velocity"), QStringLiteral("rad/s"), pk.motor_velocity, lim.velocity,
          "velocity"),
      row(QObject::tr("commanded acceleration"), QStringLiteral("rad/s²"), pk.command_acceleration,
          lim.acceleration, "acceleration"),
      row(QObject::tr("motor acceleration"), QStringLiteral("rad/s²"), pk.motor_acceleration,
          lim.acceleration, "acceleration"),
      row(QObject::tr("motor torque"), QStringLiteral("N·m"), pk.motor_torque, lim.torque,
          "torque")};
  // A limit bounds two peaks (commanded and motor): the binding one is the closer to it.
  for (std::size_t i = 0; i + 1 < rows.size(); i += 2) {
    if (rows[i].binding && rows[i + 1].binding) {
      (rows[i].ratio >= rows[i + 1].ratio ? rows[i + 1] : rows[i]).binding = false;
    }
  }
  return rows;
}

QString excitationSummary(const pipeline::ExcitationRun& run) {
  const auto& sig = run.design.signal;
  QString s = QObject::tr(
                  "%1, band %2 … %3 Hz, amplitude %4 rad, crest factor %5, %6 samples "
                  "(%7 s at T = %8 ms)")
                  .arg(QString::fromLatin1(excitation::signalKindName(run.section.kind).data()),
                       numberText(run.section.f_low_hz), numberText(run.section.f_high_hz),
                       numberText(run.design.amplitude), QString::number(sig.crest_factor, 'g', 3))
                  .arg(run.signal_samples)
                  .arg(numberText(static_cast<double>(run.signal_samples) * run.T),
                       numberText(run.T * 1e3));
  if (sig.periodic) {
    s += QObject::tr(", %1 periods of %2 samples (%3 discarded as transient)")
             .arg(sig.periods)
             .arg(sig.period_samples)
             .arg(run.section.discard_periods);
  }
  s += run.design.binding_limit.empty()
           ? QObject::tr(". The requested amplitude fits every limit.")
           : QObject::tr(". Binding: %1.").arg(QString::fromStdString(run.design.binding_limit));
  for (const auto& w : run.warnings)
    s += QStringLiteral("\n⚠ ") + QString::fromStdString(w.message);
  return s;
}

}  // namespace flexteach::ui
