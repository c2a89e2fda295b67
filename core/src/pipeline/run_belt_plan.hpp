#pragma once
// Internal to runBelt (run_belt.cpp): its first two steps, the plan of the run (method,
// objective, steppers, streamed or stored) and the design of the taught data with the closed
// forms the run is compared with.

#include <optional>
#include <vector>

#include <Eigen/Core>

#include "flexteach/common/error.hpp"
#include "flexteach/compensation/compensator.hpp"
#include "flexteach/io/project.hpp"
#include "flexteach/pipeline/run_belt.hpp"
#include "flexteach/simulation/belt_simulation.hpp"
#include "run_belt_support.hpp"

namespace flexteach::pipeline::detail {

// What the run is: the method, the objective (sampled unless streamed), the model's steppers and
// whether the run streams.
struct Plan {
  compensation::Method method = compensation::Method::kExact;
  double T = 0.0, D = 0.0;
  Eigen::Index n = 0;
  simulation::NumericStepper stepper;
  std::optional<simulation::AnalyticStepper> analytic;  // nullopt: no check, or a repeated pole
  bool stream = false;
  BeltRunOptions effective;  // options with series as the run stores them
};

// Validates the project, sets run.project, run.name, run.objective (sampled unless streamed) and
// run.model; checks the memory budget (kInfeasible).
Result<Plan> planRun(const io::Project& project, const BeltRunOptions& options, BeltRun& run);

// The taught data and the closed forms the run is compared with: stored, or (streamed) the
// recursions that sample them chunk by chunk.
struct Design {
  bool with_f = false, with_dev = false;
  Taught taught;
  std::optional<Eigen::VectorXd> ideal_dev;
  std::vector<compensation::ExactResponse> responses;  // streamed: H·r, u, ideal dev
  double u_last = 0.0;                                 // rad, u's last sample
};

// Sets run.load_ideal when stored.
Result<Design> designTaught(const Plan& plan, BeltRun& run);

}  // namespace flexteach::pipeline::detail
