#pragma once
// The arm sections of a project ("arm", "tip_motion", "ilt"; docs/design.md §2, §8–§9): the
// physical parameters of the beam, the desired tip trajectory, and the options of the inverse
// Laplace transform and of the forward check.

#include <optional>
#include <string_view>

#include "flexteach/common/error.hpp"

namespace flexteach::arm {

struct ArmParams {
  double E = 70e9;          // Pa, Young's modulus (aluminium)
  double rho = 2700.0;      // kg/m³
  double b = 0.0299;        // m, width (vertical)
  double h = 0.002;         // m, bending thickness
  double l = 1.0;           // m, length
  double c = 0.0;           // s, Kelvin–Voigt coefficient
  double M_p = 0.0;         // kg, payload mass
  double J_p = 0.0;         // kg·m², payload rotary inertia
  double gear_ratio = 5.0;  // motor angle / hub angle

  [[nodiscard]] Result<void> validate() const;
};

// `bang_bang`: P2's target, acceleration +A for duration/2, −A for duration/2 (A = 4·final/
// duration²). `rest_to_rest`: the trajectory planner's minimum-time profile under v_max, a_max,
// and with j_max set its jerk-limited S-curve (docs/design.md §3.1, §9.4).
enum class TipProfile { kBangBang, kRestToRest };
std::string_view tipProfileName(TipProfile profile);
Result<TipProfile> parseTipProfile(std::string_view text);  // kParse naming the allowed values

struct TipMotion {
  TipProfile profile = TipProfile::kBangBang;
  double duration = 1.0;           // s, motion time of the bang-bang target (> 0)
  double delay = 0.5;              // s, the tip starts moving at t = delay (>= 0)
  std::optional<double> distance;  // m, tip travel W_s(l); empty: normalised, W_s/l → 1
  double v_max = 2.0;              // m/s, rest_to_rest limit of the tip
  double a_max = 4.0;              // m/s², rest_to_rest limit of the tip
  std::optional<double> j_max;     // m/s³, rest_to_rest jerk limit (S-curve); empty: none
  double T = 0.005;                // s, period of the hub-angle samples (P2: 5 ms)
  double settle_time = 0.5;        // s, samples after the tip stops

  [[nodiscard]] Result<void> validate() const;  // field prefix `tip_motion.`
};

// The ranges of IltSettings beyond Hosono's own (laplace::kHosonoMaxTerms etc., hosono.hpp).
inline constexpr int kMaxRemovedPoles = 40;
inline constexpr int kMaxModes = 100;

// Options of Hosono's FT for the hub angle and of the forward check.
struct IltSettings {
  double a = 12.0;          // contour abscissa · t, in [1, 40]
  int k = 20;               // initial number of terms, in [1, 65536]
  int m = 15;               // Euler transformation order, in [0, 60]
  bool adaptive = true;     // raise k until `tolerance` or `k_max`
  double tolerance = 1e-9;  // rad (normalised hub angle), adaptive target
  int k_max = 4096;         // adaptive cap, in [k, 65536]
  int removed_poles = 3;    // right-half-plane poles of 1/G_tip removed before the FT, [0, 40]
  int modes = 20;           // modes of the forward-check modal model, in [1, 100]

  [[nodiscard]] Result<void> validate() const;  // field prefix `ilt.`
};

struct ArmProject {
  ArmParams arm;
  TipMotion tip_motion;
  IltSettings ilt;
  [[nodiscard]] Result<void> validate() const;
};

}  // namespace flexteach::arm
