#include "flexteach/ui/presenters/frf_view_model.hpp"

#include <QObject>
#include <cmath>
#include <limits>
#include <numbers>

#include "flexteach/belt/belt_model.hpp"
#include "flexteach/common/validate.hpp"
#include "flexteach/ui/plot/plot_palette.hpp"
#include "text.hpp"

namespace flexteach::ui {

namespace {

using identification::FrfChannel;

const SeriesStyle kFrfMeasured[] = {{palette::kBlue, Qt::SolidLine, 2.2},
                                    {palette::kRed, Qt::SolidLine, 2.2},
                                    {palette::kGreen, Qt::SolidLine, 2.0}};
const SeriesStyle kFrfModel{palette::kLightGrey, Qt::DashLine, 1.4};
const SeriesStyle kFit{palette::kAmber, Qt::DashDotLine, 1.8};
const QColor &kFrfResonance = palette::kResonance, &kFrfAnti = palette::kAntiResonance;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

std::vector<std::complex<double>> toStd(const Eigen::VectorXcd& v) {
  return {v.data(), v.data() + v.size()};
}
std::vector<double> toStd(const Eigen::VectorXd& v) { return {v.data(), v.data() + v.size()}; }

QString interval(double lo, double hi) {
  return QStringLiteral("[%1, %2]").arg(numberText(lo), numberText(hi));
}

}  // namespace

Result<BodeData> frfBodeData(const FrfAnalysis& a) {
  const auto& frf = a.measurement.frf;
  const std::vector<double> f = toStd(frf.f_hz);
  BodeData data;
  data.T = a.measurement.T;
  auto add_measured = [&](const excitation::FrfChannel& ch, int k, const QString& id,
                          const QString& label, bool visible) {
    const QString group = QStringLiteral("measured_") + id;
    data.curves.push_back(
        {group, group, label, f, toStd(ch.H), toStd(ch.coherence), kFrfMeasured[k]});
    data.legend.push_back({group, label, kFrfMeasured[k], visible});
  };
  for (std::size_t i = 0; i < frf.channels.size() && i < a.measurement.channels.size(); ++i) {
    const QString id = QString::fromStdString(a.measurement.channels[i]);
    add_measured(frf.channels[i], id == QStringLiteral("load") ? 1 : 0, id,
                 QObject::tr("measured %1/u").arg(id), true);
  }
  if (frf.ratio) {
    add_measured(*frf.ratio, 2, QStringLiteral("ratio"), QObject::tr("load/motor"), false);
  }
  // The project's model, ZOH-sampled at the measurement's T, at the measured lines.
  io::BeltProject project = a.project;
  project.motion.T = a.measurement.T;
  auto model = beltModelBode(project, f);
  if (!model) return tl::unexpected(model.error());
  for (const BodeCurve& c : model->curves) {
    if (!c.id.endsWith(QStringLiteral("_zoh"))) continue;
    const bool ratio = c.id.contains(QStringLiteral("ratio"));
    if (ratio && !frf.ratio) continue;
    // The model's ratio is shown and hidden with the measured ratio (one legend entry).
    data.curves.push_back({c.id,
                           ratio ? QStringLiteral("measured_ratio") : QStringLiteral("model"),
                           QObject::tr("project ") + c.name,
                           f,
                           c.H,
                           {},
                           kFrfModel});
  }
  data.legend.push_back(
      {QStringLiteral("model"), QObject::tr("project model (ZOH)"), kFrfModel, true});
  if (a.fit) {
    for (const auto& ch : a.fit->channels) {
      const QString id =
          QStringLiteral("fit_") + utf8Text(identification::frfChannelName(ch.channel));
      data.curves.push_back(
          {id,
           QStringLiteral("fit"),
           QObject::tr("fitted %1").arg(utf8Text(identification::frfChannelName(ch.channel))),
           toStd(a.fit->f_hz),
           toStd(ch.model),
           {},
           kFit});
    }
    data.legend.push_back({QStringLiteral("fit"), QObject::tr("fitted model"), kFit, true});
    // Each measured channel's phase on the branch of its fitted model.
    for (BodeCurve& c : data.curves) {
      if (!c.id.startsWith(QStringLiteral("measured_"))) continue;
      const QString fit_id = QStringLiteral("fit_") + c.id.mid(9);
      for (const BodeCurve& m : data.curves) {
        if (m.id == fit_id && m.H.size() == c.H.size()) c.phase_deg = phaseNearDeg(c.H, m.H);
      }
    }
    if (a.fit->has_resonance) {
      data.resonance_hz = a.fit->resonance_hz.value;
      data.markers.push_back(
          {data.resonance_hz,
           QObject::tr("fitted resonance %1 Hz").arg(numberText(data.resonance_hz)), kFrfResonance,
           Qt::DashLine});
    }
    data.antiresonance_hz = a.fit->antiresonance_hz.value;
    data.markers.push_back(
        {data.antiresonance_hz,
         QObject::tr("fitted anti-resonance %1 Hz").arg(numberText(data.antiresonance_hz)),
         kFrfAnti, Qt::DotLine});
  } else {
    data.markers = model->markers;  // the project model's
  }
  data.summary = frfSummary(a);
  return data;
}

std::vector<FrfTableRow> frfTableRows(const FrfAnalysis& a) {
  std::vector<FrfTableRow> rows;
  if (!a.fit) return rows;
  const auto& fit = *a.fit;
  for (const auto& p : fit.identified) {
    rows.push_back({utf8Text(identification::beltParamName(p.param)) +
                        (p.at_bound ? QObject::tr(" (at bound)") : QString()),
                    numberText(p.initial), numberText(p.value), interval(p.ci_low, p.ci_high),
                    utf8Text(identification::beltParamUnit(p.param))});
  }
  if (fit.delay_fitted) {
    const double h = fit.t_quantile * fit.delay_std_error;
    rows.push_back({QObject::tr("delay τ"), QStringLiteral("—"), numberText(fit.delay_s),
                    interval(fit.delay_s - h, fit.delay_s + h), QStringLiteral("s")});
  }
  auto model = belt::makeBeltModel(a.project.drive);
  const auto& d = a.project.drive;
  const double f_a = std::sqrt(d.K_L / d.J_L) / (2.0 * std::numbers::pi);
  const double z_a = d.D_L / (2.0 * std::sqrt(d.K_L * d.J_L));
  auto modal = [&](const QString& name, const identification::ModalEstimate& m, double project,
                   const QString& unit) {
    rows.push_back(
        {name, numberText(project), numberText(m.value), interval(m.ci_low, m.ci_high), unit});
  };
  if (fit.has_resonance) {
    modal(QObject::tr("resonance f_r"), fit.resonance_hz, model ? model->resonance_hz : kNaN,
          QStringLiteral("Hz"));
    modal(QObject::tr("resonance ζ_r"), fit.resonance_zeta, model ? model->resonance_zeta : kNaN,
          QStringLiteral("–"));
  }
  modal(QObject::tr("anti-resonance f_a"), fit.antiresonance_hz, f_a, QStringLiteral("Hz"));
  modal(QObject::tr("anti-resonance ζ_a"), fit.antiresonance_zeta, z_a, QStringLiteral("–"));
  return rows;
}

QString frfSummary(const FrfAnalysis& a) {
  const auto& m = a.measurement;
  QString s = QObject::tr("Measurement #%1 (%2) on run #%3: %4, %5 averages, %6 lines, T = %7 ms.")
                  .arg(m.measurement_id)
                  .arg(QString::fromStdString(m.source))
                  .arg(m.run_id)
                  .arg(utf8Text(pipeline::frfMethodName(m.method)))
                  .arg(m.frf.averages)
                  .arg(m.frf.f_hz.size())
                  .arg(numberText(m.T * 1e3));
  if (a.fit) {
    const auto& f = *a.fit;
    s += QObject::tr(" Fit: σ = %1, %2 of the lines within 2 noise bands, condition number %3%4.")
             .arg(QString::number(f.sigma, 'g', 3),
                  std::isnan(f.within_noise_band)
                      ? QObject::tr("—")
                      : QString::number(100.0 * f.within_noise_band, 'f', 0) + QStringLiteral(" %"),
                  QString::number(f.condition_number, 'g', 3),
                  f.converged ? QString() : QObject::tr(", not converged"));
    for (const auto& w : f.warnings)
      s += QStringLiteral("\n⚠ ") + QString::fromStdString(w.message);
  } else {
    s += QObject::tr("\nNo fit: %1").arg(QString::fromStdString(a.fit_error));
  }
  for (const auto& w : m.warnings) s += QStringLiteral("\n⚠ ") + QString::fromStdString(w.message);
  return s;
}

}  // namespace flexteach::ui
