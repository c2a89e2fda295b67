#pragma once
// Bode plots: frequency responses as magnitude [dB] and phase [deg] over a logarithmic frequency
// axis [Hz], with a coherence panel (0 … 1) when a curve carries one and vertical lines at the
// resonance and anti-resonance. modelBode computes the open project's model responses (belt:
// G_M, G_L and load/motor, continuous G(jω) and the ZOH-sampled G_d(e^{jωT}) at the servo period;
// arm: G_tip(jω) with its first modes); bodePlotSpec draws any BodeData. Pure functions (Qt Core
// and Gui types only), any thread.

#include <complex>
#include <vector>

#include <QString>

#include "flexteach/common/error.hpp"
#include "flexteach/io/project.hpp"
#include "flexteach/ui/plot/plot_spec.hpp"

namespace flexteach::ui {

struct BodeCurve {
  QString id;     // unique: "motor_zoh"
  QString group;  // legend entry that shows/hides it
  QString name;   // cursor readout: "G_M ZOH"
  std::vector<double> f_hz;
  std::vector<std::complex<double>> H;  // rad/rad (or m/m for the arm's tip)
  std::vector<double> coherence;        // γ² per line; empty: no coherence
  SeriesStyle style;
  // The phase to draw [deg]; empty: arg H unwrapped along f (unwrappedPhaseDeg).
  std::vector<double> phase_deg{};
};

struct BodeData {
  std::vector<BodeCurve> curves;
  std::vector<LegendEntry> legend;
  std::vector<PlotVLine> markers;  // resonance, anti-resonance, modes
  QString summary;                 // one or two lines for the dialog
  // Model figures (belt): NaN when there is none.
  double resonance_hz = 0.0, resonance_zeta = 0.0;
  double antiresonance_hz = 0.0, antiresonance_zeta = 0.0;
  double T = 0.0;  // s, the servo period of the sampled responses (0: continuous only)
};

// Magnitude in dB, phase in degrees unwrapped along f starting in (−180°, 180°].
std::vector<double> magnitudeDb(const std::vector<std::complex<double>>& H);
std::vector<double> unwrappedPhaseDeg(const std::vector<std::complex<double>>& H);
// n frequencies log-spaced over [f_low, f_high] Hz (n ≥ 2).
std::vector<double> logFrequencies(double f_low, double f_high, int n);
// arg H in degrees on the branch nearest to a reference curve's unwrapped phase (same lines):
// ref + wrap(arg H − arg ref). A noisy measured phase then follows its model through a sharp
// anti-resonance instead of taking the other way round at a ±180° step.
std::vector<double> phaseNearDeg(const std::vector<std::complex<double>>& H,
                                 const std::vector<std::complex<double>>& reference);

// The belt model's responses at `f_hz` (empty: log-spaced from min(f_a, f_r)/30 to 0.49/T, 600
// points): G_M = row 0, G_L = row 2 of belt::BeltModel::physical, load/motor = G_L/G_M, each
// continuous (solid) and ZOH-sampled at motion.T (dashed); markers at the model's resonance_hz
// and the anti-resonance √(K_L/J_L)/2π. `prefix` names the curves' groups ("model"), `tag` the
// legend ("project model"). Errors: those of makeBeltModel, discretize and the responses.
Result<BodeData> beltModelBode(const io::BeltProject& belt, std::vector<double> f_hz = {},
                               const QString& prefix = QStringLiteral("model"),
                               const QString& tag = QString());
// View → Bode: beltModelBode for belt projects, G_tip(jω) of arm::BeamModel with its first three
// modes marked for arm projects; kInvalidArgument for multi-axis projects (select an axis).
Result<BodeData> modelBode(const io::Project& project);

// Panels "magnitude" [dB], "phase" [deg] and, when a curve has coherence, "coherence" [–] fixed
// to 0 … 1.05; x: frequency f [Hz], logarithmic; markers as vertical lines.
PlotSpec bodePlotSpec(const BodeData& data);

}  // namespace flexteach::ui
