#include "flexteach/identification/identify_belt.hpp"
#include "flexteach/common/demand.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include <Eigen/SVD>
#include <unsupported/Eigen/LevenbergMarquardt>

#include "fit_problem.hpp"
#include "flexteach/analysis/measurement_compare.hpp"
#include "flexteach/belt/belt_model.hpp"
#include "flexteach/common/validate.hpp"
#include "flexteach/simulation/belt_simulation.hpp"

namespace flexteach::identification {

namespace {

using detail::checkData;
using detail::FitProblem;
using detail::ParamMap;
using detail::startingPoints;
using detail::stopReason;
using detail::tQuantile975;
using Functor = detail::LmFunctor<FitProblem>;

// RMS model change per unit relative parameter change, over max|measured|, below which a
// parameter counts as not identifiable (K_L of the paper's belt: 1e-5; ×1e5 stiffer, on the
// motor: 1.2e-6, the simulation's rounding).
constexpr double kMinSensitivity = 3e-6;

std::string identifiedChannelNames(const IdentifyData& d) {
  if (d.motor && d.load) return "the motor and load channels";
  return d.motor ? "the motor channel" : "the load channel";
}

Error identifyCancelled() { return Error{ErrorCode::kCancelled, "identification cancelled"}; }

// The cross-correlation offset of the starting model's simulation against the first mapped
// channel (0 when params.max_offset_s is 0 or no offset is found).
Result<double> startingOffset(const IdentifyData& data, const IdentifyParams& params,
                              const Eigen::VectorXd& t_rel) {
  const Eigen::Index n = data.t.size();
  auto start_model = belt::makeBeltModel(params.initial);
  if (!start_model) return fail(start_model.error());
  const double T = data.T;
  const auto sim_n = std::max<Eigen::Index>(
      data.u.size(),
      static_cast<Eigen::Index>(std::ceil((t_rel[n - 1] + params.max_offset_s) / T)) + 4);
  Eigen::VectorXd u_long = data.u;
  if (sim_n > u_long.size()) {
    const Eigen::Index old = u_long.size();
    u_long.conservativeResize(sim_n);
    u_long.tail(sim_n - old).setConstant(data.u[old - 1]);
  }
  auto start_sim = simulation::simulateNumeric(*start_model, u_long, T);
  if (!start_sim) return fail(start_sim.error());
  const bool use_motor = data.motor.has_value();
  const Eigen::VectorXd& meas0 = use_motor ? *data.motor : *data.load;
  const Eigen::VectorXd& sim0 = use_motor ? start_sim->motor_pos : start_sim->load_pos;
  double offset_start = 0.0;
  if (params.max_offset_s > 0.0) {
    analysis::CompareParams cp;
    cp.max_offset_s = params.max_offset_s;
    auto cmp = analysis::compareChannel(
        {0.0, T, std::span<const double>(sim0.data(), static_cast<std::size_t>(sim0.size()))},
        {std::span<const double>(t_rel.data(), static_cast<std::size_t>(n)),
         std::span<const double>(meas0.data(), static_cast<std::size_t>(n))},
        cp);
    if (!cmp) return fail(cmp.error().withContext("time offset estimate"));
    if (cmp->offset_estimated) offset_start = cmp->offset_s;
  }
  return offset_start;
}

// The best of the Levenberg–Marquardt runs from every starting point.
struct LmOutcome {
  Eigen::VectorXd x;
  Eigen::LevenbergMarquardtSpace::Status status = Eigen::LevenbergMarquardtSpace::NotStarted;
  Eigen::Index iterations = 0, nfev = 0;
};

// Errors: kCancelled, kNotConverged (too many evaluations).
Result<LmOutcome> fitFromStarts(FitProblem& problem, const IdentifyParams& params,
                                const std::vector<Eigen::VectorXd>& starts) {
  Functor functor(&problem);
  LmOutcome o;
  double best = std::numeric_limits<double>::infinity();
  for (const Eigen::VectorXd& x0 : starts) {
    Eigen::LevenbergMarquardt<Functor> lm(functor);
    lm.setMaxfev(params.max_evaluations > 0 ? params.max_evaluations
                                            : 400 * (problem.inputs() + 1));
    lm.setXtol(1e-10);
    lm.setFtol(1e-12);
    lm.setFactor(1.0);  // θ is a log: a first step of about e^±1
    Eigen::VectorXd xi = x0;
    const auto st = lm.minimize(xi);
    if (problem.cancelled()) return fail(identifyCancelled());
    if (lm.fnorm() < best) {
      best = lm.fnorm();
      o.x = xi;
      o.status = st;
      o.iterations = lm.iterations();
      o.nfev = lm.nfev();
    }
  }
  using namespace Eigen::LevenbergMarquardtSpace;
  if (o.status == TooManyFunctionEvaluation) {
    return fail(ErrorCode::kNotConverged,
                "the fit did not converge within " + std::to_string(o.nfev) +
                    " evaluations; check the channel mapping, the units and the starting project");
  }
  if (o.status == ImproperInputParameters || o.status == UserAsked || o.status == NotStarted) {
    return FLEXTEACH_BUG("Levenberg–Marquardt refused its input");
  }
  return o;
}

// The fitted model per mapped channel (measured, model, residual, RMS); returns the residual.
Eigen::VectorXd addChannels(const IdentifyData& data, const Eigen::VectorXd& measured,
                            const Eigen::VectorXd& model, IdentifyResult& out) {
  const Eigen::Index n = data.t.size();
  const Eigen::VectorXd resid = measured - model;
  Eigen::Index at = 0;
  for (auto [name, v] : {std::pair{"motor", &data.motor}, std::pair{"load", &data.load}}) {
    if (!*v) continue;
    ChannelFit c;
    c.channel = name;
    c.measured = **v;
    c.model = model.segment(at, n);
    c.residual = resid.segment(at, n);
    c.rms = std::sqrt(c.residual.squaredNorm() / static_cast<double>(n));
    out.channels.push_back(std::move(c));
    at += n;
  }
  out.residuals = static_cast<std::size_t>(resid.size());
  return resid;
}

// out.identified for every free parameter and the entries of x the statistics use (the
// offset's last): a parameter at a bound is held there (its column is ~0) with a warning.
std::vector<Eigen::Index> activeEntries(const IdentifyParams& params,
                                        const std::vector<ParamMap>& maps, const Eigen::VectorXd& x,
                                        int p_count, IdentifyResult& out) {
  std::vector<Eigen::Index> active;
  for (std::size_t j = 0; j < maps.size(); ++j) {
    IdentifiedParam ip;
    ip.param = params.free[j];
    ip.initial = getParam(params.initial, ip.param);
    ip.value = getParam(out.params, ip.param);
    ip.bounds = ParamBounds{maps[j].lower, maps[j].upper};
    ip.at_bound = maps[j].atBound(x[static_cast<Eigen::Index>(j)]);
    ip.ci_low = ip.ci_high = ip.value;
    if (ip.at_bound) {
      out.warnings.push_back({"parameter_at_bound",
                              std::string(beltParamName(ip.param)) + " ended at its bound (" +
                                  formatNumber(ip.value) + " " +
                                  std::string(beltParamUnit(ip.param)) +
                                  "): its interval is not meaningful; widen the bound or fix it"});
    } else {
      active.push_back(static_cast<Eigen::Index>(j));
    }
    out.identified.push_back(ip);
  }
  if (params.fit_offset) active.push_back(p_count - 1);
  for (const Eigen::Index c : active) {
    out.names.push_back((params.fit_offset && c == p_count - 1)
                            ? "offset"
                            : std::string(beltParamName(params.free[static_cast<std::size_t>(c)])));
  }
  return active;
}

// Refuses a parameter the model hardly depends on (measured with a 1 % step: the fine
// difference step of the Jacobian would amplify the simulation's rounding, ~1e-8 rad, which
// grows with the belt stiffness, into a spurious column) and a rank-deficient Jacobian.
// Errors: kInfeasible naming the parameters, kCancelled.
Result<void> checkIdentifiable(FitProblem& problem, const IdentifyData& data,
                               const IdentifyParams& params, const std::vector<ParamMap>& maps,
                               const std::vector<Eigen::Index>& active, const Eigen::VectorXd& x,
                               const Eigen::MatrixXd& J, const detail::JacobianSvd& jsvd,
                               const IdentifyResult& out) {
  const auto m = static_cast<Eigen::Index>(active.size());
  const int p_count = problem.inputs();
  const double motion = std::max(problem.measured().cwiseAbs().maxCoeff(), 1e-300);
  const double rms_scale = std::sqrt(static_cast<double>(J.rows()));
  Eigen::VectorXd sensitivity = Eigen::VectorXd::Constant(m, 1.0);  // RMS change per unit
  for (Eigen::Index j = 0; j < m; ++j) {                            // relative change / motion
    const Eigen::Index c = active[static_cast<std::size_t>(j)];
    if (params.fit_offset && c == p_count - 1) continue;
    const auto& map = maps[static_cast<std::size_t>(c)];
    const double v = getParam(out.params, params.free[static_cast<std::size_t>(c)]);
    const double h = 0.01 * v / map.derivative(x[c]);  // θ step of a 1 % change
    Eigen::VectorXd xp = x, xm = x;
    xp[c] += h;
    xm[c] -= h;
    auto mp = problem.model(xp);
    auto mm = problem.model(xm);
    if (problem.cancelled()) return fail(identifyCancelled());
    if (!mp || !mm) continue;
    sensitivity[j] = (*mp - *mm).norm() / 0.02 / rms_scale / motion;
  }
  if ((sensitivity.array() < kMinSensitivity).any()) {
    std::string list;
    for (Eigen::Index j = 0; j < m; ++j) {
      if (sensitivity[j] < kMinSensitivity) {
        list += (list.empty() ? "" : ", ") + out.names[static_cast<std::size_t>(j)];
      }
    }
    return fail(ErrorCode::kInfeasible,
                "not identifiable from " + identifiedChannelNames(data) + ": " + list +
                    " (the model hardly depends on it: a relative change moves the model by less "
                    "than " +
                    formatNumber(kMinSensitivity) +
                    " of the motion); fix it at its project value, or add the other channel");
  }
  if (jsvd.smin < params.rank_tolerance * jsvd.smax) {
    const std::string list = detail::nullDirectionNames(jsvd, out.names);
    return fail(ErrorCode::kInfeasible,
                "not identifiable from " + identifiedChannelNames(data) + ": " + list +
                    " (the Jacobian is rank deficient: relative singular value " +
                    formatNumber(jsvd.smax > 0 ? jsvd.smin / jsvd.smax : 0.0) +
                    " < rank_tolerance " + formatNumber(params.rank_tolerance) +
                    "); fix one of them at its project value, or add the other channel");
  }
  return {};
}

// Standard errors, confidence intervals and correlation of the active entries by the delta
// method (dp/dx per entry; the offset's is T, its unit is samples).
void addStatistics(const IdentifyParams& params, const std::vector<ParamMap>& maps,
                   const std::vector<Eigen::Index>& active, const Eigen::VectorXd& x, int p_count,
                   double T, const detail::JacobianSvd& jsvd, IdentifyResult& out) {
  const auto m = static_cast<Eigen::Index>(active.size());
  const Eigen::MatrixXd cov = detail::covarianceOf(jsvd, out.sigma);
  Eigen::VectorXd g(m);
  for (Eigen::Index j = 0; j < m; ++j) {
    const Eigen::Index c = active[static_cast<std::size_t>(j)];
    g[j] = (params.fit_offset && c == p_count - 1)
               ? T
               : maps[static_cast<std::size_t>(c)].derivative(x[c]);
  }
  const Eigen::MatrixXd cov_p = g.asDiagonal() * cov * g.asDiagonal();
  out.correlation = detail::correlationOf(cov_p);
  for (Eigen::Index j = 0; j < m; ++j) {
    const Eigen::Index c = active[static_cast<std::size_t>(j)];
    const double se = std::sqrt(std::max(cov_p(j, j), 0.0));
    if (params.fit_offset && c == p_count - 1) {
      out.offset_std_error = se;
      continue;
    }
    IdentifiedParam& ip = out.identified[static_cast<std::size_t>(c)];
    ip.std_error = se;
    ip.ci_low = ip.value - out.t_quantile * se;
    ip.ci_high = ip.value + out.t_quantile * se;
    if (se > ip.value) {
      out.warnings.push_back(
          {"poorly_determined", std::string(beltParamName(ip.param)) +
                                    " is poorly determined by this log: standard error " +
                                    formatNumber(se) + " > value " + formatNumber(ip.value)});
    }
  }
}

}  // namespace

// The starting offset, the fit from every starting point, the fitted channels, then the
// statistics of the parameters not at a bound (once they are shown to be identifiable).
Result<IdentifyResult> identifyBelt(const IdentifyData& data, const IdentifyParams& params) {
  if (auto r = params.validate(); !r) return fail(r.error());
  if (auto r = checkData(data, params); !r) return fail(r.error());
  const Eigen::VectorXd t_rel = data.t.array() - data.t[0];
  // The initial parameters (D_L = 0 starts at a load damping ratio of 1e-3 instead, a log map
  // cannot leave 0) and the cross-correlation offset of the starting model.
  const std::vector<ParamMap> maps =
      detail::makeParamMaps(params.initial, params.free, params.bounds);
  auto offset_start = startingOffset(data, params, t_rel);
  if (!offset_start) return fail(offset_start.error());
  IdentifyData rel = data;
  rel.t = t_rel;
  FitProblem problem(rel, params, maps, *offset_start);
  const int p_count = problem.inputs();
  const auto starts = startingPoints(problem, params, maps, data.T);
  if (problem.cancelled()) return fail(identifyCancelled());
  auto lm = fitFromStarts(problem, params, starts);
  if (!lm) return fail(lm.error());
  const Eigen::VectorXd& x = lm->x;

  IdentifyResult out;
  out.converged = true;
  out.stop_reason = std::string(stopReason(lm->status));
  out.iterations = static_cast<int>(lm->iterations);
  out.params = problem.paramsAt(x);
  out.offset_s = problem.offsetAt(x);
  out.offset_initial_s = *offset_start;
  out.offset_fitted = params.fit_offset;
  out.t = t_rel;
  auto model = problem.model(x);
  if (!model) {
    if (problem.cancelled()) return fail(identifyCancelled());
    return fail(ErrorCode::kNotConverged,
                "the fit ended on an invalid model; check the channel mapping and units");
  }
  Eigen::MatrixXd J;
  if (!problem.jacobian(x, J)) return fail(identifyCancelled());
  out.evaluations = problem.evaluations();
  const Eigen::VectorXd resid = addChannels(data, problem.measured(), *model, out);

  const std::vector<Eigen::Index> active = activeEntries(params, maps, x, p_count, out);
  const auto m = static_cast<Eigen::Index>(active.size());
  const auto dof = static_cast<double>(resid.size() - m);
  out.sigma = dof > 0 ? std::sqrt(resid.squaredNorm() / dof) : 0.0;
  out.t_quantile = tQuantile975(std::max(dof, 1.0));
  out.correlation = Eigen::MatrixXd::Identity(m, m);
  if (m == 0) return out;
  Eigen::MatrixXd Ja(J.rows(), m);
  for (Eigen::Index j = 0; j < m; ++j) Ja.col(j) = J.col(active[static_cast<std::size_t>(j)]);
  const detail::JacobianSvd jsvd = detail::analyseJacobian(Ja);
  out.condition_number = jsvd.condition_number;
  if (auto r = checkIdentifiable(problem, data, params, maps, active, x, J, jsvd, out); !r) {
    return fail(r.error());
  }
  addStatistics(params, maps, active, x, p_count, data.T, jsvd, out);
  return out;
}

}  // namespace flexteach::identification
