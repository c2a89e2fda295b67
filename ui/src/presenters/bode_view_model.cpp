#include "flexteach/ui/presenters/bode_view_model.hpp"

#include <QObject>
#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include "flexteach/arm/beam_model.hpp"
#include "flexteach/belt/belt_model.hpp"
#include "flexteach/common/validate.hpp"
#include "flexteach/lti/frequency_response.hpp"
#include "flexteach/ui/plot/plot_palette.hpp"
#include "text.hpp"

namespace flexteach::ui {

namespace {

constexpr double kTwoPi = 2.0 * std::numbers::pi;
const QColor &kBodeMotor = palette::kBlue, &kBodeLoad = palette::kRed,
             &kBodeRatio = palette::kGreen;
const QColor &kBodeResonance = palette::kResonance, &kBodeAnti = palette::kAntiResonance;

}  // namespace

std::vector<double> magnitudeDb(const std::vector<std::complex<double>>& H) {
  std::vector<double> out;
  out.reserve(H.size());
  for (const auto& h : H) out.push_back(20.0 * std::log10(std::max(std::abs(h), 1e-300)));
  return out;
}

std::vector<double> unwrappedPhaseDeg(const std::vector<std::complex<double>>& H) {
  std::vector<double> out;
  out.reserve(H.size());
  double prev = 0.0;
  for (std::size_t i = 0; i < H.size(); ++i) {
    double p = std::arg(H[i]) * 180.0 / std::numbers::pi;
    if (i > 0) p -= 360.0 * std::round((p - prev) / 360.0);
    out.push_back(p);
    prev = p;
  }
  return out;
}

std::vector<double> logFrequencies(double f_low, double f_high, int n) {
  std::vector<double> f(static_cast<std::size_t>(std::max(n, 2)));
  const double a = std::log(f_low), b = std::log(f_high);
  for (std::size_t i = 0; i < f.size(); ++i) {
    f[i] = std::exp(a + (b - a) * static_cast<double>(i) / static_cast<double>(f.size() - 1));
  }
  return f;
}

std::vector<double> phaseNearDeg(const std::vector<std::complex<double>>& H,
                                 const std::vector<std::complex<double>>& reference) {
  std::vector<double> out = unwrappedPhaseDeg(reference);
  for (std::size_t i = 0; i < out.size() && i < H.size(); ++i) {
    out[i] += std::arg(H[i] / reference[i]) * 180.0 / std::numbers::pi;
  }
  return out;
}

Result<BodeData> beltModelBode(const io::BeltProject& belt, std::vector<double> f_hz,
                               const QString& prefix, const QString& tag) {
  auto model = belt::makeBeltModel(belt.drive);
  if (!model) return tl::unexpected(model.error());
  const double T = belt.motion.T;
  auto sampled = lti::discretize(model->physical, T, lti::Hold::kZoh);
  if (!sampled) return tl::unexpected(sampled.error());
  const auto& d = belt.drive;
  const double f_a = std::sqrt(d.K_L / d.J_L) / kTwoPi;
  const double f_r = model->has_belt_mode ? model->resonance_hz : f_a;
  if (f_hz.empty()) f_hz = logFrequencies(std::min(f_a, f_r) / 30.0, 0.49 / T, 600);
  BodeData data;
  data.T = T;
  data.resonance_hz =
      model->has_belt_mode ? model->resonance_hz : std::numeric_limits<double>::quiet_NaN();
  data.resonance_zeta = model->resonance_zeta;
  data.antiresonance_hz = f_a;
  data.antiresonance_zeta = d.D_L / (2.0 * std::sqrt(d.K_L * d.J_L));
  struct Channel {
    const char* id;
    QString name;
    QColor color;
  };
  const Channel channels[] = {{"motor", QStringLiteral("G_M"), kBodeMotor},
                              {"load", QStringLiteral("G_L"), kBodeLoad},
                              {"ratio", QStringLiteral("G_L/G_M"), kBodeRatio}};
  for (int sampled_kind = 0; sampled_kind < 2; ++sampled_kind) {
    const bool zoh = sampled_kind == 1;
    std::vector<std::complex<double>> H[3];
    for (double f : f_hz) {
      auto r = zoh ? lti::discreteResponse(*sampled, kTwoPi * f)
                   : lti::continuousResponse(model->physical, kTwoPi * f);
      if (!r) return tl::unexpected(r.error());
      H[0].push_back((*r)(0));
      H[1].push_back((*r)(2));
      H[2].push_back((*r)(2) / (*r)(0));
    }
    for (int c = 0; c < 3; ++c) {
      const QString group = prefix + QLatin1Char('_') + QLatin1String(channels[c].id) +
                            (zoh ? QStringLiteral("_zoh") : QString());
      const QString name =
          channels[c].name +
          (zoh ? QObject::tr(" ZOH, T = %1 ms").arg(numberText(T * 1e3)) : QStringLiteral("(jω)"));
      const SeriesStyle style{channels[c].color, zoh ? Qt::DashLine : Qt::SolidLine,
                              zoh ? 1.4 : 2.0};
      data.curves.push_back({group,
                             group,
                             tag.isEmpty() ? name : tag + QLatin1Char(' ') + name,
                             f_hz,
                             H[c],
                             {},
                             style});
      data.legend.push_back({group, data.curves.back().name, style, true});
    }
  }
  if (model->has_belt_mode) {
    data.markers.push_back({model->resonance_hz,
                            QObject::tr("resonance %1 Hz").arg(numberText(model->resonance_hz)),
                            kBodeResonance, Qt::DashLine});
  }
  data.markers.push_back(
      {f_a, QObject::tr("anti-resonance %1 Hz").arg(numberText(f_a)), kBodeAnti, Qt::DotLine});
  data.summary = QObject::tr(
                     "Belt model: resonance %1 Hz (ζ = %2), anti-resonance √(K_L/J_L)/2π = %3 Hz "
                     "(ζ = %4). Solid: continuous G(jω); dashed: ZOH-sampled G_d(e^{jωT}) at the "
                     "servo period T = %5 ms (what a periodic measurement of the samples gives).")
                     .arg(model->has_belt_mode ? numberText(model->resonance_hz)
                                               : QObject::tr("— (overdamped)"),
                          numberText(model->resonance_zeta), numberText(f_a),
                          numberText(data.antiresonance_zeta), numberText(T * 1e3));
  return data;
}

namespace {

Result<BodeData> armModelBode(const arm::ArmProject& project) {
  auto beam = arm::BeamModel::make(project.arm);
  if (!beam) return tl::unexpected(beam.error());
  const std::vector<arm::Mode> modes = beam->modes(3);
  const double f1 = modes.front().omega / kTwoPi;
  const double f3 = modes.back().omega / kTwoPi;
  BodeData data;
  const std::vector<double> f_hz = logFrequencies(f1 / 20.0, 3.0 * f3, 800);
  std::vector<std::complex<double>> H;
  for (double f : f_hz) H.push_back(beam->tipTransfer(arm::Complex(0.0, kTwoPi * f)));
  const SeriesStyle style{kBodeMotor, Qt::SolidLine, 2.0};
  data.curves.push_back(
      {QStringLiteral("tip"), QStringLiteral("tip"), QObject::tr("G_tip(jω)"), f_hz, H, {}, style});
  data.legend.push_back(
      {QStringLiteral("tip"), QObject::tr("G_tip(jω) = W(l)/(l θ_hub)"), style, true});
  QStringList modes_text;
  for (std::size_t i = 0; i < modes.size(); ++i) {
    const double f = modes[i].omega / kTwoPi;
    data.markers.push_back({f, QObject::tr("mode %1: %2 Hz").arg(i + 1).arg(numberText(f)),
                            i == 0 ? kBodeResonance : kBodeAnti, Qt::DashLine});
    modes_text << QObject::tr("%1 Hz (ζ = %2)").arg(numberText(f), numberText(modes[i].zeta));
  }
  data.resonance_hz = f1;
  data.resonance_zeta = modes.front().zeta;
  data.antiresonance_hz = std::numeric_limits<double>::quiet_NaN();
  data.summary = QObject::tr(
                     "Flexible arm: tip over hub angle G_tip(jω) of the Euler–Bernoulli "
                     "beam (continuous); modes %1.")
                     .arg(modes_text.join(QStringLiteral(", ")));
  return data;
}

}  // namespace

Result<BodeData> modelBode(const io::Project& project) {
  switch (project.kind) {
    case io::ProjectKind::kBelt:
      return beltModelBode(project.belt);
    case io::ProjectKind::kArm:
      return armModelBode(project.arm);
    case io::ProjectKind::kMulti:
      break;
  }
  return fail(ErrorCode::kInvalidArgument,
              "the Bode plot shows one axis: open the axis as a belt or arm project");
}

PlotSpec bodePlotSpec(const BodeData& data) {
  PlotSpec spec;
  spec.x_label = QObject::tr("frequency f [Hz]");
  spec.x_log = true;
  auto panel = [](const char* id, const QString& label, const QString& unit,
                  const QString& short_label) {
    PlotPanelSpec p;
    p.id = QLatin1String(id);
    p.y_label = label;
    p.unit = unit;
    p.y_short = short_label;
    return p;
  };
  PlotPanelSpec mag = panel("magnitude", QObject::tr("magnitude |G| [dB]"), QStringLiteral("dB"),
                            QObject::tr("|G| [dB]"));
  PlotPanelSpec phase =
      panel("phase", QObject::tr("phase ∠G [deg]"), QStringLiteral("deg"), QObject::tr("∠G [deg]"));
  PlotPanelSpec coh = panel("coherence", QObject::tr("coherence γ² [–]"), QStringLiteral("–"),
                            QObject::tr("γ² [–]"));
  coh.y_range = std::make_pair(0.0, 1.05);
  for (const BodeCurve& c : data.curves) {
    const QVector<double> f = toQVector(c.f_hz);
    mag.series.push_back({c.id, c.group, c.name, f, toQVector(magnitudeDb(c.H)), c.style});
    phase.series.push_back({c.id, c.group, c.name, f,
                            toQVector(c.phase_deg.empty() ? unwrappedPhaseDeg(c.H) : c.phase_deg),
                            c.style});
    if (!c.coherence.empty()) {
      coh.series.push_back({c.id, c.group, c.name, f, toQVector(c.coherence), c.style});
    }
  }
  const bool with_coherence = !coh.series.empty();
  spec.panels.push_back(std::move(mag));
  spec.panels.push_back(std::move(phase));
  if (with_coherence) spec.panels.push_back(std::move(coh));
  spec.legend = data.legend;
  spec.vlines = data.markers;
  return spec;
}

}  // namespace flexteach::ui
