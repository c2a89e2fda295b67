// The belt project's parameter table (docs/design.md §2, §4, §5).
#include "param_builders.hpp"

namespace flexteach::ui::detail {

namespace {

const QString kDrive = QStringLiteral("Drive");
const QString kMotion = QStringLiteral("Motion");
const QString kCompensation = QStringLiteral("Compensation");

void addDriveRows(ParamTable& t) {
  const belt::BeltParams d;
  const QString& drive = kDrive;
  t.push_back(makeNumber(
      "drive.Kp", drive, "Position loop gain", "K<sub>p</sub>", "1/s", 1, 500, d.Kp,
      "Position loop gain of the servo: τ_M = Kp·Kv·(u − θ_M) − Kv·θ̇_M.",
      [](const io::Project& p) { return p.belt.drive.Kp; },
      [](io::Project& p, double v) { p.belt.drive.Kp = v; }));
  t.push_back(makeNumber(
      "drive.Kv", drive, "Velocity gain", "K<sub>v</sub>", "N·m·s/rad", 1e-5, 1, d.Kv,
      "Servo amplifier velocity gain (N·m·s/rad = kg·m²/s).",
      [](const io::Project& p) { return p.belt.drive.Kv; },
      [](io::Project& p, double v) { p.belt.drive.Kv = v; }));
  t.push_back(makeNumber(
      "drive.J_M", drive, "Motor inertia", "J<sub>M</sub>", "kg·m²", 1e-7, 1e-2, d.J_M,
      "Motor-side inertia: rotor plus motor pulley. With P1's gains the rigid-body poles are real "
      "only if J_M + J_L < Kv/(4·Kp).",
      [](const io::Project& p) { return p.belt.drive.J_M; },
      [](io::Project& p, double v) { p.belt.drive.J_M = v; }));
  t.push_back(makeNumber(
      "drive.J_L", drive, "Load inertia", "J<sub>L</sub>", "kg·m²", 1e-7, 1e-2, d.J_L,
      "Load-side inertia. The velocity spikes grow with J_L/K_L: the ideal motor angle is "
      "H·r + (D_L/K_L)·H·ṙ + (J_L/K_L)·H·r̈.",
      [](const io::Project& p) { return p.belt.drive.J_L; },
      [](io::Project& p, double v) { p.belt.drive.J_L = v; }));
  t.push_back(makeNumber(
      "drive.K_L", drive, "Belt stiffness", "K<sub>L</sub>", "N·m/rad", 0.1, 1e5, d.K_L,
      "Angular stiffness of the belt referred to the motor pulley (P1: 0.0513 kN·m/rad).",
      [](const io::Project& p) { return p.belt.drive.K_L; },
      [](io::Project& p, double v) { p.belt.drive.K_L = v; }));
  t.push_back(makeNumber(
      "drive.D_L", drive, "Load damping", "D<sub>L</sub>", "N·m·s/rad", 0, 1e-1, d.D_L,
      "Viscous damping of the load (≥ 0).", [](const io::Project& p) { return p.belt.drive.D_L; },
      [](io::Project& p, double v) { p.belt.drive.D_L = v; }));
}

void addMotionRows(ParamTable& t) {
  const trajectory::MotionParams m;
  const QString& motion = kMotion;
  ParamMeta dist = makeNumber(
      "motion.distance", motion, "Distance", "D", "rad", -100, 100, m.distance,
      "Signed move of the objective trajectory (ignored when the project has a move sequence).",
      [](const io::Project& p) { return p.belt.motion.distance; },
      [](io::Project& p, double v) { p.belt.motion.distance = v; });
  dist.step = 0.1;
  t.push_back(dist);
  t.push_back(makeNumber(
      "motion.v_max", motion, "Velocity limit", "v<sub>max</sub>", "rad/s", 0.1, 1000, m.v_max,
      "Velocity limit |ṙ| ≤ v_max of the objective trajectory (P1 constraint 1).",
      [](const io::Project& p) { return p.belt.motion.v_max; },
      [](io::Project& p, double v) { p.belt.motion.v_max = v; }));
  t.push_back(makeNumber(
      "motion.a_max", motion, "Acceleration limit", "a<sub>max</sub>", "rad/s²", 1, 1e5, m.a_max,
      "Acceleration limit |r̈| ≤ a_max of the objective trajectory (P1 constraint 2).",
      [](const io::Project& p) { return p.belt.motion.a_max; },
      [](io::Project& p, double v) { p.belt.motion.a_max = v; }));
  ParamMeta j_max = makeNumber(
      "motion.j_max", motion, "Jerk limit", "j<sub>max</sub>", "rad/s³", 1, 1e12, kNaN,
      "Optional jerk limit |r⃛| ≤ j_max: the objective becomes the time-optimal 7-phase S-curve "
      "(piecewise cubic) instead of the trapezoid; the feed-forward stays exact.",
      [](const io::Project& p) { return fromOptional(p.belt.motion.j_max); },
      [](io::Project& p, double v) { p.belt.motion.j_max = toOptional(v); });
  j_max.type = ParamType::kOptional;
  t.push_back(j_max);
  t.push_back(makeNumber(
      "motion.T", motion, "Servo period", "T", "s", 5e-5, 1e-2, m.T,
      "Period of the taught data: the servo's interpolation cycle. The servo holds each sample "
      "(ZOH), so the load lags H·r by about T/2.",
      [](const io::Project& p) { return p.belt.motion.T; },
      [](io::Project& p, double v) { p.belt.motion.T = v; }));
  ParamMeta profile = makeNumber(
      "motion.profile", motion, "Profile", "", "—", 0, 1, 0,
      "exact: the continuous minimum-time optimum sampled at kT (switches off the grid).\n"
      "grid: phases of whole periods, limits lowered, target reached exactly on a sample.",
      [](const io::Project& p) {
        return p.belt.motion.profile == trajectory::ProfileMode::kGrid ? 1.0 : 0.0;
      },
      [](io::Project& p, double v) {
        p.belt.motion.profile =
            v > 0.5 ? trajectory::ProfileMode::kGrid : trajectory::ProfileMode::kExact;
      });
  profile.type = ParamType::kChoice;
  profile.choices = {"exact", "grid"};
  profile.choice_labels = {"exact (sampled optimum)", "grid (whole periods)"};
  t.push_back(profile);
  t.push_back(makeNumber(
      "motion.settle_time", motion, "Settle time", "t<sub>s</sub>", "s", 0, 10, m.settle_time,
      "Samples appended after the motion, held at the target: the time shown after the move.",
      [](const io::Project& p) { return p.belt.motion.settle_time; },
      [](io::Project& p, double v) { p.belt.motion.settle_time = v; }));
}

void addMotorLimitRows(ParamTable& t) {
  const QString& motion = kMotion;
  ParamMeta lim_v = makeNumber(
      "motion.motor_limits.velocity", motion, "Motor velocity limit", "ω<sub>M,max</sub>", "rad/s",
      1, 1e4, kNaN,
      "Optional limit of the motor velocity, checked against the taught "
      "data and the simulated motor (a warning when exceeded).",
      [](const io::Project& p) { return fromOptional(p.belt.motion.motor_limits.velocity); },
      [](io::Project& p, double v) { p.belt.motion.motor_limits.velocity = toOptional(v); });
  lim_v.type = ParamType::kOptional;
  t.push_back(lim_v);
  ParamMeta lim_a = makeNumber(
      "motion.motor_limits.acceleration", motion, "Motor acceleration limit", "α<sub>M,max</sub>",
      "rad/s²", 1, 1e6, kNaN, "Optional limit of the motor acceleration (a warning when exceeded).",
      [](const io::Project& p) { return fromOptional(p.belt.motion.motor_limits.acceleration); },
      [](io::Project& p, double v) { p.belt.motion.motor_limits.acceleration = toOptional(v); });
  lim_a.type = ParamType::kOptional;
  t.push_back(lim_a);
  ParamMeta lim_t = makeNumber(
      "motion.motor_limits.torque", motion, "Motor torque limit", "τ<sub>M,max</sub>", "N·m", 0.01,
      100, kNaN, "Optional limit of the servo torque τ_M (a warning when exceeded).",
      [](const io::Project& p) { return fromOptional(p.belt.motion.motor_limits.torque); },
      [](io::Project& p, double v) { p.belt.motion.motor_limits.torque = toOptional(v); });
  lim_t.type = ParamType::kOptional;
  t.push_back(lim_t);
}

void addCompensationRows(ParamTable& t) {
  const compensation::CompensationParams c;
  const QString& comp = kCompensation;
  ParamMeta method = makeNumber(
      "compensation.method", comp, "Method", "", "—", 0, 4, 0,
      "How u = F·r is computed. exact: closed form on the piecewise-quadratic objective "
      "(default); zoh, foh, tustin: F discretised and run on r(kT); none: u = r.",
      [](const io::Project& p) { return static_cast<double>(p.belt.compensation.method); },
      [](io::Project& p, double v) {
        p.belt.compensation.method = static_cast<compensation::Method>(std::lround(v));
      });
  method.type = ParamType::kChoice;
  method.choices = {"exact", "zoh", "foh", "tustin", "none"};
  method.choice_labels = {"exact (closed form)", "ZOH", "FOH", "Tustin", "none (u = r)"};
  t.push_back(method);
  t.push_back(makeNumber(
      "compensation.gamma", comp, "Filter pole", "γ", "rad/s", 1, 5000, c.gamma,
      "The four coincident poles of H(s) = γ⁴/(s+γ)⁴ lie at −γ. A larger γ follows r more "
      "closely but makes larger motor velocity spikes (ideal peak (J_L/K_L)·ΔA·γ·27e⁻³/6).",
      [](const io::Project& p) { return p.belt.compensation.gamma; },
      [](io::Project& p, double v) { p.belt.compensation.gamma = v; }));
  ParamMeta target = makeNumber(
      "compensation.target", comp, "Target", "", "—", 0, 1, 0,
      "Which output the compensator inverts: the load (F = H/G_L) or the motor (F = H/G_M).",
      [](const io::Project& p) {
        return p.belt.compensation.target == compensation::Target::kMotor ? 1.0 : 0.0;
      },
      [](io::Project& p, double v) {
        p.belt.compensation.target =
            v > 0.5 ? compensation::Target::kMotor : compensation::Target::kLoad;
      });
  target.type = ParamType::kChoice;
  target.choices = {"load", "motor"};
  target.choice_labels = {"load θ_L (F = H/G_L)", "motor θ_M (F = H/G_M)"};
  t.push_back(target);
  t.push_back(makeNumber(
      "compensation.spike_window_gamma", comp, "Spike window", "W·γ", "1/γ", 1, 1000,
      c.spike_window_gamma,
      "Window W = value/γ after each acceleration switch in which the velocity spike is "
      "measured; switches closer than W form one cluster.",
      [](const io::Project& p) { return p.belt.compensation.spike_window_gamma; },
      [](io::Project& p, double v) { p.belt.compensation.spike_window_gamma = v; }));
}

}  // namespace

ParamTable makeBeltTable() {
  ParamTable t;
  addDriveRows(t);
  addMotionRows(t);
  addMotorLimitRows(t);
  addCompensationRows(t);
  return t;
}

}  // namespace flexteach::ui::detail
