// The arm project's parameter table (docs/design.md §2, §9): the fields of arm::ArmProject.
#include "param_builders.hpp"

#include "flexteach/laplace/hosono.hpp"

namespace flexteach::ui::detail {

namespace {

void addArmRows(ParamTable& t) {
  const arm::ArmParams a;
  const QString beam = QStringLiteral("Arm");
  const QString payload = QStringLiteral("Payload");
  const QString drive = QStringLiteral("Drive");
  t.push_back(makeNumber(
      "arm.E", beam, "Young's modulus", "E", "Pa", 1e9, 4e11, a.E,
      "Young's modulus of the arm material (aluminium 70 GPa; P2 does not state the material).",
      [](const io::Project& p) { return p.arm.arm.E; },
      [](io::Project& p, double v) { p.arm.arm.E = v; }));
  t.push_back(makeNumber(
      "arm.rho", beam, "Density", "ρ", "kg/m³", 500, 20000, a.rho, "Density of the arm material.",
      [](const io::Project& p) { return p.arm.arm.rho; },
      [](io::Project& p, double v) { p.arm.arm.rho = v; }));
  t.push_back(makeNumber(
      "arm.b", beam, "Width", "b", "m", 1e-3, 0.5, a.b,
      "Width of the section (vertical; P2: 29.9 mm). The arm bends in the horizontal plane.",
      [](const io::Project& p) { return p.arm.arm.b; },
      [](io::Project& p, double v) { p.arm.arm.b = v; }));
  t.push_back(makeNumber(
      "arm.h", beam, "Bending thickness", "h", "m", 1e-4, 0.1, a.h,
      "Thickness in the bending direction (P2: 2.0 mm); EI = E·b·h³/12.",
      [](const io::Project& p) { return p.arm.arm.h; },
      [](io::Project& p, double v) { p.arm.arm.h = v; }));
  t.push_back(makeNumber(
      "arm.l", beam, "Length", "l", "m", 0.05, 10, a.l, "Length of the arm from hub to tip.",
      [](const io::Project& p) { return p.arm.arm.l; },
      [](io::Project& p, double v) { p.arm.arm.l = v; }));
  t.push_back(makeNumber(
      "arm.c", beam, "Damping", "c", "s", 0, 0.01, a.c,
      "Kelvin–Voigt coefficient: EI(1 + c∂t). ζ_n = c·ω_n/2. With c > 0 the exact inverse of a "
      "target with acceleration jumps is ill-posed (regularised, with a warning).",
      [](const io::Project& p) { return p.arm.arm.c; },
      [](io::Project& p, double v) { p.arm.arm.c = v; }));
  t.push_back(makeNumber(
      "arm.M_p", payload, "Payload mass", "M<sub>p</sub>", "kg", 0, 10, a.M_p,
      "Mass at the tip (P2's payload case: 0.1 kg). A payload whose first period exceeds the "
      "motion time needs a swing-back of the hub.",
      [](const io::Project& p) { return p.arm.arm.M_p; },
      [](io::Project& p, double v) { p.arm.arm.M_p = v; }));
  t.push_back(makeNumber(
      "arm.J_p", payload, "Payload inertia", "J<sub>p</sub>", "kg·m²", 0, 1, a.J_p,
      "Rotary inertia of the payload about the tip; J_p > 0 adds an undamped zero pair.",
      [](const io::Project& p) { return p.arm.arm.J_p; },
      [](io::Project& p, double v) { p.arm.arm.J_p = v; }));
  ParamMeta gear = makeNumber(
      "arm.gear_ratio", drive, "Gear ratio", "n", "1", 1, 200, a.gear_ratio,
      "Motor angle = gear ratio · hub angle.",
      [](const io::Project& p) { return p.arm.arm.gear_ratio; },
      [](io::Project& p, double v) { p.arm.arm.gear_ratio = v; });
  gear.step = 1.0;
  t.push_back(gear);
}

void addTipMotionRows(ParamTable& t) {
  const arm::TipMotion tm;
  const QString tip = QStringLiteral("Tip motion");
  ParamMeta profile = makeNumber(
      "tip_motion.profile", tip, "Profile", "", "—", 0, 1, 0,
      "bang_bang: P2's target, +A for half the motion time, −A for the other half.\n"
      "rest_to_rest: the planner's minimum-time profile under the tip's v_max and a_max.",
      [](const io::Project& p) {
        return p.arm.tip_motion.profile == arm::TipProfile::kRestToRest ? 1.0 : 0.0;
      },
      [](io::Project& p, double v) {
        p.arm.tip_motion.profile =
            v > 0.5 ? arm::TipProfile::kRestToRest : arm::TipProfile::kBangBang;
      });
  profile.type = ParamType::kChoice;
  profile.choices = {"bang_bang", "rest_to_rest"};
  profile.choice_labels = {"bang-bang (P2)", "rest to rest (v, a limits)"};
  t.push_back(profile);
  t.push_back(makeNumber(
      "tip_motion.duration", tip, "Motion time", "t<sub>f</sub>", "s", 0.05, 10, tm.duration,
      "Motion time of the bang-bang tip target (P2: 1 s).",
      [](const io::Project& p) { return p.arm.tip_motion.duration; },
      [](io::Project& p, double v) { p.arm.tip_motion.duration = v; }));
  t.push_back(makeNumber(
      "tip_motion.delay", tip, "Delay", "τ", "s", 0, 5, tm.delay,
      "The tip starts moving at t = delay; the non-causal inverse moves the hub before that.",
      [](const io::Project& p) { return p.arm.tip_motion.delay; },
      [](io::Project& p, double v) { p.arm.tip_motion.delay = v; }));
  ParamMeta distance = makeNumber(
      "tip_motion.distance", tip, "Tip travel", "W<sub>s</sub>(l)", "m", 0.01, 5, kNaN,
      "Tip travel; unchecked: normalised, W_s/l → 1.",
      [](const io::Project& p) { return fromOptional(p.arm.tip_motion.distance); },
      [](io::Project& p, double v) { p.arm.tip_motion.distance = toOptional(v); });
  distance.type = ParamType::kOptional;
  t.push_back(distance);
  t.push_back(makeNumber(
      "tip_motion.v_max", tip, "Tip velocity limit", "v<sub>max</sub>", "m/s", 0.01, 100, tm.v_max,
      "Velocity limit of the tip (rest_to_rest profile).",
      [](const io::Project& p) { return p.arm.tip_motion.v_max; },
      [](io::Project& p, double v) { p.arm.tip_motion.v_max = v; }));
  t.push_back(makeNumber(
      "tip_motion.a_max", tip, "Tip acceleration limit", "a<sub>max</sub>", "m/s²", 0.01, 1000,
      tm.a_max, "Acceleration limit of the tip (rest_to_rest profile).",
      [](const io::Project& p) { return p.arm.tip_motion.a_max; },
      [](io::Project& p, double v) { p.arm.tip_motion.a_max = v; }));
  ParamMeta j_max = makeNumber(
      "tip_motion.j_max", tip, "Tip jerk limit", "j<sub>max</sub>", "m/s³", 0.01, 1e6, kNaN,
      "Optional, rest to rest only: the tip follows the planner's jerk-limited S-curve, so the "
      "hub has no oscillation near the switches (the bang-bang target's acceleration jumps ask "
      "the dispersive beam for ever faster hub motion there) at the cost of a slightly longer "
      "move.",
      [](const io::Project& p) { return fromOptional(p.arm.tip_motion.j_max); },
      [](io::Project& p, double v) { p.arm.tip_motion.j_max = toOptional(v); });
  j_max.type = ParamType::kOptional;
  t.push_back(j_max);
  t.push_back(makeNumber(
      "tip_motion.T", tip, "Sample period", "T", "s", 1e-4, 0.1, tm.T,
      "Period of the hub-angle samples (P2: 5 ms).",
      [](const io::Project& p) { return p.arm.tip_motion.T; },
      [](io::Project& p, double v) { p.arm.tip_motion.T = v; }));
  t.push_back(makeNumber(
      "tip_motion.settle_time", tip, "Settle time", "t<sub>s</sub>", "s", 0, 10, tm.settle_time,
      "Samples after the tip stops.",
      [](const io::Project& p) { return p.arm.tip_motion.settle_time; },
      [](io::Project& p, double v) { p.arm.tip_motion.settle_time = v; }));
}

void addIltRows(ParamTable& t) {
  const arm::IltSettings il;
  const QString ilt = iltSection();
  t.push_back(makeNumber(
      "ilt.a", ilt, "Contour abscissa", "a", "1", laplace::kHosonoMinA, laplace::kHosonoMaxA, il.a,
      "Hosono's a: the contour is Re s = a/t. Below a ≈ 12 the error is e^(−2a)·max|f(3t)|, "
      "above it round-off ≈ ε·e^a dominates.",
      [](const io::Project& p) { return p.arm.ilt.a; },
      [](io::Project& p, double v) { p.arm.ilt.a = v; }));
  ParamMeta k = makeNumber(
      "ilt.k", ilt, "Terms", "k", "1", 1, laplace::kHosonoMaxTerms, il.k,
      "Initial number of terms of the series (raised when adaptive); the k the last run reached "
      "is in the note above.",
      [](const io::Project& p) { return double(p.arm.ilt.k); },
      [](io::Project& p, double v) { p.arm.ilt.k = int(std::lround(v)); });
  k.step = 1;
  t.push_back(k);
  ParamMeta m = makeNumber(
      "ilt.m", ilt, "Euler order", "m", "1", 0, laplace::kHosonoMaxM, il.m,
      "Order of the Euler transformation.",
      [](const io::Project& p) { return double(p.arm.ilt.m); },
      [](io::Project& p, double v) { p.arm.ilt.m = int(std::lround(v)); });
  m.step = 1;
  t.push_back(m);
  ParamMeta adaptive = makeNumber(
      "ilt.adaptive", ilt, "Adaptive k", "", "—", 0, 1, 1,
      "Raise k until the tolerance is met or k_max is reached.",
      [](const io::Project& p) { return p.arm.ilt.adaptive ? 1.0 : 0.0; },
      [](io::Project& p, double v) { p.arm.ilt.adaptive = v > 0.5; });
  adaptive.type = ParamType::kChoice;
  adaptive.choices = {"false", "true"};
  adaptive.choice_labels = {"off (fixed k)", "on (raise k to the tolerance)"};
  t.push_back(adaptive);
  t.push_back(makeNumber(
      "ilt.tolerance", ilt, "Tolerance", "ε", "rad", 1e-12, 1e-3, il.tolerance,
      "Target of the adaptive k (normalised hub angle).",
      [](const io::Project& p) { return p.arm.ilt.tolerance; },
      [](io::Project& p, double v) { p.arm.ilt.tolerance = v; }));
  ParamMeta kmax = makeNumber(
      "ilt.k_max", ilt, "Maximum terms", "k<sub>max</sub>", "1", 1, 65536, il.k_max,
      "Cap of the adaptive k: a higher cap is more accurate for kinked targets, and slower.",
      [](const io::Project& p) { return double(p.arm.ilt.k_max); },
      [](io::Project& p, double v) { p.arm.ilt.k_max = int(std::lround(v)); });
  kmax.step = 256;
  t.push_back(kmax);
  ParamMeta poles = makeNumber(
      "ilt.removed_poles", ilt, "Removed RHP poles", "", "1", 0, 40, il.removed_poles,
      "Right-half-plane poles of 1/G_tip subtracted before the FT (3 suffice for the defaults).",
      [](const io::Project& p) { return double(p.arm.ilt.removed_poles); },
      [](io::Project& p, double v) { p.arm.ilt.removed_poles = int(std::lround(v)); });
  poles.step = 1;
  t.push_back(poles);
  ParamMeta modes = makeNumber(
      "ilt.modes", ilt, "Modes (forward check)", "", "1", 1, 100, il.modes,
      "Modes of the modal model that drives the forward check of the tip.",
      [](const io::Project& p) { return double(p.arm.ilt.modes); },
      [](io::Project& p, double v) { p.arm.ilt.modes = int(std::lround(v)); });
  modes.step = 1;
  t.push_back(modes);
}

}  // namespace

ParamTable makeArmTable() {
  ParamTable t;
  addArmRows(t);
  addTipMotionRows(t);
  addIltRows(t);
  return t;
}

}  // namespace flexteach::ui::detail
