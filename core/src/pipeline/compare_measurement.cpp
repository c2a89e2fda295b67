#include "flexteach/pipeline/compare_measurement.hpp"

#include <algorithm>
#include <nlohmann/json.hpp>
#include <optional>

#include "flexteach/io/project.hpp"
#include "flexteach/trajectory/planner.hpp"

namespace flexteach::pipeline {

namespace {

Error invalidInput(std::string message) {
  return Error{ErrorCode::kInvalidArgument, std::move(message)};
}

Result<analysis::UniformSignal> uniform(const storage::RunRecord& run, const std::string& name) {
  const storage::Series* s = storage::findSeries(run.series, name);
  if (s == nullptr) {
    std::string names;
    for (const auto& x : run.series) names += (names.empty() ? "" : ", ") + x.name;
    return fail(invalidInput("run " + std::to_string(run.id) + " has no series \"" + name + "\"" +
                             (names.empty() ? " (no series loaded)" : " (it has " + names + ")")));
  }
  if (!(s->dt > 0.0)) {
    return fail(invalidInput("run " + std::to_string(run.id) + " series \"" + name +
                             "\" is not uniformly sampled (dt = 0)"));
  }
  return analysis::UniformSignal{s->t0, s->dt, s->values};
}

nlohmann::json peak(const analysis::Peak& p) { return {{"value", p.value}, {"t", p.t}}; }

nlohmann::json stats(const analysis::ErrorStats& s) {
  return {{"rms", s.rms},
          {"max", s.max},
          {"mean", s.mean},
          {"samples", s.samples},
          {"overlap_s", s.overlap_s}};
}

}  // namespace

Result<MeasurementComparison> compareMeasurement(const storage::RunRecord& run,
                                                 const storage::MeasurementRecord& m,
                                                 const analysis::CompareParams& params) {
  if (auto v = params.validate(); !v) return fail(v.error());
  if (run.id != 0 && m.run_id != 0 && m.run_id != run.id) {
    return fail(invalidInput("measurement " + std::to_string(m.id) + " belongs to run " +
                             std::to_string(m.run_id) + ", not to run " + std::to_string(run.id)));
  }
  std::vector<std::pair<std::string, std::string>> pairs;
  if (run.kind == "belt") {
    pairs = {{"motor_pos", "comp_motor_pos"}, {"load_pos", "comp_load_pos"}};
  } else if (run.kind == "arm") {
    pairs = {{"motor_pos", "motor"}, {"load_pos", "hub"}};
  } else {
    return fail(invalidInput("run " + std::to_string(run.id) + " has kind \"" + run.kind +
                             "\"; measurements can be compared with belt and arm runs"));
  }
  const storage::Series* t = storage::findSeries(m.series, "t");
  if (t == nullptr) {
    return fail(invalidInput("measurement " + std::to_string(m.id) + " has no time series \"t\""));
  }
  MeasurementComparison out;
  out.run_id = run.id;
  out.measurement_id = m.id;
  out.kind = run.kind;
  out.params = params;

  // Belt spikes: v − d/dt(H·r) per switch of the re-planned objective.
  std::optional<analysis::SpikeReference> reference;
  if (run.kind == "belt" && storage::findSeries(run.series, "load_ideal") != nullptr) {
    auto rv = uniform(run, "load_ideal");
    if (!rv) return fail(rv.error());
    reference = analysis::SpikeReference{*rv, {}, 0.0};
    if (run.project_json) {
      auto project = io::parseProject(*run.project_json);
      if (project && project->kind == io::ProjectKind::kBelt) {
        auto objective = trajectory::planTrajectory(project->belt.motion);
        const auto& cp = project->belt.compensation;
        if (objective && objective->T == rv->dt) {
          reference->switches = objective->switches();
          reference->window = cp.spike_window_gamma / cp.gamma;
        }
      }
    }
  }

  for (const auto& [channel, simulated] : pairs) {
    const storage::Series* measured = storage::findSeries(m.series, channel);
    if (measured == nullptr) continue;
    auto sim = uniform(run, simulated);
    if (!sim) return fail(sim.error());
    const analysis::SpikeReference* ref = nullptr;
    if (reference && reference->position.values.size() == sim->values.size()) ref = &*reference;
    auto c = analysis::compareChannel(*sim, {t->values, measured->values}, params, ref);
    if (!c) return fail(c.error().withContext(channel));
    out.channels.push_back({channel, simulated, sim->dt, std::move(*c)});
  }
  if (out.channels.empty()) {
    return fail(invalidInput("measurement " + std::to_string(m.id) +
                             " has neither \"motor_pos\" nor \"load_pos\" to compare"));
  }
  return out;
}

nlohmann::json toJson(const MeasurementComparison& c) {
  nlohmann::json channels = nlohmann::json::array();
  for (const auto& ch : c.channels) {
    const analysis::ChannelComparison& r = ch.result;
    nlohmann::json spikes = nlohmann::json::array();
    for (const auto& s : r.spikes) {
      spikes.push_back({{"switch_time", s.switch_time},
                        {"switch_count", s.switch_count},
                        {"simulated", peak(s.simulated)},
                        {"measured", peak(s.measured)}});
    }
    nlohmann::json spike = nullptr;
    if (r.simulated_spike && r.measured_spike) {
      spike = {{"simulated", peak(*r.simulated_spike)}, {"measured", peak(*r.measured_spike)}};
    }
    channels.push_back({{"channel", ch.channel},
                        {"simulated", ch.simulated},
                        {"offset_s", r.offset_s},
                        {"offset_samples", r.offset_s / ch.dt},
                        {"offset_estimated", r.offset_estimated},
                        {"offset_at_limit", r.offset_at_limit},
                        {"correlation", r.correlation},
                        {"aligned", stats(r.aligned)},
                        {"unaligned", stats(r.unaligned)},
                        {"peak_velocity",
                         {{"simulated", peak(r.simulated_peak_velocity)},
                          {"measured", peak(r.measured_peak_velocity)}}},
                        {"spike", spike},
                        {"spikes", spikes}});
  }
  return {{"run_id", c.run_id},
          {"measurement_id", c.measurement_id},
          {"kind", c.kind},
          {"max_offset_s", c.params.max_offset_s},
          {"channels", channels}};
}

}  // namespace flexteach::pipeline
