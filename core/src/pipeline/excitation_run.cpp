#include "flexteach/pipeline/excitation_run.hpp"

#include <algorithm>
#include <cmath>
#include <nlohmann/json.hpp>

#include "flexteach/common/validate.hpp"
#include "flexteach/storage/records.hpp"
#include "flexteach/trajectory/planner.hpp"
#include "require_belt.hpp"

namespace flexteach::pipeline {

namespace {

using excitation::ExcitationPeaks;
using ExcitationKind = excitation::SignalKind;

bool periodicKind(ExcitationKind k) {
  return k == ExcitationKind::kPrbs || k == ExcitationKind::kMultisine;
}

// The limits left for e on top of the move: L − peak(move). kInfeasible when none is left.
Result<trajectory::MotorLimits> limitsLeft(const trajectory::MotorLimits& l,
                                           const ExcitationPeaks& move) {
  trajectory::MotorLimits out = l;
  const auto reduce = [](std::optional<double>& lim, double used,
                         const char* name) -> Result<void> {
    if (!lim) return {};
    if (!(used < *lim)) {
      return fail(ErrorCode::kInfeasible,
                  std::string("motion.motor_limits.") + name + " " + formatNumber(*lim) +
                      " is used up by the move alone (peak " + formatNumber(used) +
                      "): no room for the excitation on it");
    }
    lim = *lim - used;
    return {};
  };
  if (auto r =
          reduce(out.velocity, std::max(move.command_velocity, move.motor_velocity), "velocity");
      !r) {
    return fail(r.error());
  }
  if (auto r = reduce(out.acceleration,
                      std::max(move.command_acceleration, move.motor_acceleration), "acceleration");
      !r) {
    return fail(r.error());
  }
  if (auto r = reduce(out.torque, move.motor_torque, "torque"); !r) return fail(r.error());
  return out;
}

io::ExcitationSection applyOptions(io::ExcitationSection s, const ExcitationOptions& o,
                                   const excitation::DesignParams& unresolved) {
  if (o.kind) s.kind = *o.kind;
  if (o.band) {
    s.f_low_hz = o.band->f_low_hz;
    s.f_high_hz = o.band->f_high_hz;
  }
  if (o.amplitude) s.amplitude = *o.amplitude;
  if (o.duration_s) {
    s.duration_s = *o.duration_s;
    if (periodicKind(s.kind) && !o.periods) {
      excitation::SignalParams one = unresolved.signal;
      one.kind = s.kind;
      one.periods = 1;
      const double period = static_cast<double>(one.periodLength()) * unresolved.signal.T;
      const double n = std::ceil(*o.duration_s / period);
      s.periods = n >= 1.0 && n < 1e6 ? static_cast<int>(n) : (n < 1.0 ? 1 : 1000000);
    }
  }
  if (o.periods) s.periods = *o.periods;
  return s;
}

}  // namespace

io::Project effectiveProject(const ExcitationRun& run) {
  io::Project p = run.project;
  p.belt.excitation = run.section;
  return p;
}

Result<ExcitationRun> runExcitation(const io::Project& project, const ExcitationOptions& options) {
  if (auto k = detail::requireBeltKind(project, "an excitation"); !k) return fail(k.error());
  if (auto r = project.validate(); !r) return fail(r.error());
  const io::BeltProject& b = project.belt;
  ExcitationRun run;
  run.project = project;
  run.T = b.motion.T;
  excitation::DesignParams raw;  // only T and the period settings matter for --duration
  raw.signal.T = run.T;
  const io::ExcitationSection given = b.excitation.value_or(io::ExcitationSection{});
  raw.signal.prbs_order = given.prbs_order;
  raw.signal.divider = given.divider;
  raw.signal.period_samples = given.period_samples;
  run.section = applyOptions(given, options, raw);
  auto params = run.section.designParams(b.drive, run.T);
  if (!params) return fail(params.error());
  run.params = *params;
  run.section.f_low_hz = params->signal.f_low_hz;  // resolved: the stored project reproduces it
  run.section.f_high_hz = params->signal.f_high_hz;
  auto model = belt::makeBeltModel(b.drive);
  if (!model) return fail(model.error());

  Eigen::VectorXd move;
  run.design_limits = b.motion.motor_limits;
  if (run.section.base == io::ExcitationBase::kMove) {
    auto r = trajectory::planTrajectory(b.motion);
    if (!r) return fail(r.error());
    move = r->pos;
    auto sim = excitation::simulatePeaks(*model, move, run.T);
    if (!sim) return fail(sim.error());
    auto left = limitsLeft(b.motion.motor_limits, sim->peaks);
    if (!left) return fail(left.error());
    run.design_limits = *left;
  }
  auto design = excitation::designExcitation(*model, run.design_limits, run.params);
  if (!design) return fail(design.error());
  run.design = std::move(*design);
  run.warnings = run.design.warnings;
  const Eigen::VectorXd& e = run.design.signal.e;
  run.signal_samples = e.size();
  const Eigen::Index n = std::max(e.size(), move.size());
  Eigen::VectorXd rel = Eigen::VectorXd::Constant(n, e.size() > 0 ? e[e.size() - 1] : 0.0);
  rel.head(e.size()) = e;
  if (move.size() > 0) {
    rel.head(move.size()) += move;
    rel.tail(n - move.size()).array() += move[move.size() - 1];
  }
  auto sim = excitation::simulatePeaks(*model, rel, run.T);
  if (!sim) return fail(sim.error());
  const double start = run.section.start_position;
  run.peaks = sim->peaks;
  run.u = rel.array() + start;
  run.base = Eigen::VectorXd::Constant(n, start);
  if (move.size() > 0) {
    run.base.head(move.size()) += move;
    run.base.tail(n - move.size()).array() += move[move.size() - 1];
  }
  run.motor_pos = sim->motor_pos.array() + start;
  run.load_pos = sim->load_pos.array() + start;
  const auto P = run.design.signal.period_samples;
  if (move.size() > 0 && run.design.signal.periodic &&
      move.size() > static_cast<Eigen::Index>(run.section.discard_periods) * P) {
    run.warnings.push_back(
        {"excitation_on_move",
         "the move lasts " + formatNumber(static_cast<double>(move.size()) * run.T) +
             " s, longer than the " + std::to_string(run.section.discard_periods) +
             " discarded period(s): its response is not periodic and biases the periodic FRF"});
  }
  return run;
}

}  // namespace flexteach::pipeline
