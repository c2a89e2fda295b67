#include "run_belt_plan.hpp"

#include <utility>

#include "flexteach/trajectory/planner.hpp"
#include "require_belt.hpp"

namespace flexteach::pipeline::detail {

namespace {

// u's last sample of a streamed run, as the full pass forms it (the chunk from a reseed).
double streamedLastU(const trajectory::Trajectory& r, const compensation::ExactResponse& u) {
  const std::size_t k0 = (r.sample_count - 1) / 64 * 64;
  Eigen::VectorXd pos(static_cast<Eigen::Index>(r.sample_count - k0)), vel(pos.size()),
      acc(pos.size()), y;
  trajectory::sampleTrajectory(r, k0, r.sample_count, nullptr, pos.data(), vel.data(), acc.data());
  const compensation::ExactResponse::SampleTarget target{&u,      &y,      nullptr,
                                                         nullptr, nullptr, nullptr};
  compensation::ExactResponse::sampleChunk(
      r, {k0, r.sample_count, pos.data(), vel.data(), acc.data()}, {&target, 1});
  return y[y.size() - 1];
}

}  // namespace

Result<Plan> planRun(const io::Project& project, const BeltRunOptions& options, BeltRun& run) {
  if (auto k = requireBeltKind(project, "runBelt"); !k) return fail(k.error());
  if (auto v = project.belt.validate(); !v) return fail(v.error());
  run.project = project.belt;
  run.name = project.name;
  Plan plan;
  plan.method = options.method.value_or(project.belt.compensation.method);
  run.project.compensation.method = plan.method;

  // Planned without samples first: the sample count decides the memory (checked below) and
  // whether the run streams.
  auto objective = trajectory::planTrajectory(project.belt.motion, false);
  if (!objective) return fail(objective.error());
  run.objective = std::move(*objective);
  trajectory::Trajectory& r = run.objective;
  plan.T = r.T;
  plan.D = r.exact.finalPosition();
  plan.n = static_cast<Eigen::Index>(r.sample_count);
  auto model = belt::makeBeltModel(project.belt.drive);
  if (!model) return fail(model.error());
  run.model = std::move(*model);
  auto stepper = simulation::NumericStepper::make(run.model, plan.T);
  if (!stepper) return fail(stepper.error());
  plan.stepper = *stepper;
  if (options.analytic_check) {
    auto a = simulation::AnalyticStepper::make(run.model, plan.T);
    if (!a) return fail(a.error());
    plan.analytic = std::move(*a);  // nullopt: a repeated pole, simulateAnalytic (stored)
  }
  const bool exact_or_none =
      plan.method == compensation::Method::kExact || plan.method == compensation::Method::kNone;
  // Streamed: exact or none, the analytic stepper (or no check), and few enough switches for
  // the chunks' closed forms to equal the whole pass's (compensator.hpp).
  plan.stream = !options.series && exact_or_none && (plan.analytic || !options.analytic_check) &&
                r.exact.switches().size() <= compensation::kMaxSwitchesForChunks;
  plan.effective = options;
  plan.effective.series = !plan.stream;
  if (auto b = checkMemoryBudget(estimateBeltRunBytes(r.sample_count, plan.effective, plan.method),
                                 options, plan.T, r.sample_count, "the run");
      !b) {
    return fail(b.error());
  }
  if (!plan.stream) {
    for (Eigen::VectorXd* v : {&r.t, &r.pos, &r.vel, &r.acc}) v->resize(plan.n);
    trajectory::sampleTrajectory(r, 0, r.sample_count, r.t.data(), r.pos.data(), r.vel.data(),
                                 r.acc.data());
  }
  return plan;
}

// The closed forms, in one pass over the samples (they share the pole at −γ, whose recursion
// is then advanced once, exact.cpp): the exact F·r (not for method none), the ideal load H·r,
// and the closed-form spikes of the ideally compensated load to compare with (load target
// only). The exact u's derivatives only for their maxima (not stored).
Result<Design> designTaught(const Plan& plan, BeltRun& run) {
  const compensation::CompensationParams& cp = run.project.compensation;
  const trajectory::Trajectory& r = run.objective;
  const compensation::Compensator f = compensation::makeCompensator(run.model, cp.gamma, cp.target);
  Design d;
  d.with_f = plan.method != compensation::Method::kNone;
  d.with_dev = d.with_f && cp.target == compensation::Target::kLoad;
  d.u_last = plan.D;
  std::vector<compensation::ExactRequest> requests{
      {compensation::makeFilter(cp.gamma), false, false}};
  if (d.with_f) requests.push_back({f, false, plan.method == compensation::Method::kExact});
  if (d.with_dev) {
    requests.push_back(
        {compensation::makeIdealSpikeFilter(run.project.drive, cp.gamma), false, false});
  }
  if (!plan.stream) {
    auto exact = compensation::exactSamples(requests, r);
    if (!exact) return fail(exact.error());
    run.load_ideal = std::move((*exact)[0].u);
    auto t = taughtData(f, r, plan.method, d.with_f ? &(*exact)[1] : nullptr);
    if (!t) return fail(t.error());
    d.taught = std::move(*t);
    if (d.with_dev) d.ideal_dev = std::move((*exact)[2].u);
    d.u_last = d.taught.u[plan.n - 1];
    return d;
  }
  for (const auto& q : requests) {
    auto resp = compensation::ExactResponse::make(q.f, r.exact);
    if (!resp) return fail(resp.error());
    d.responses.push_back(std::move(*resp));
  }
  if (d.with_f) {
    d.u_last = streamedLastU(r, d.responses[1]);
  } else {
    d.taught.max_abs_vel = r.peak_velocity;
    d.taught.max_abs_acc = r.peak_acceleration;
  }
  return d;
}

}  // namespace flexteach::pipeline::detail
