// fitFrf's statistics at the optimum (the shared ones of fit_common.hpp) and the modal figures.

#include <cmath>
#include <limits>
#include <numbers>
#include <string>

#include "fit_frf_problem.hpp"
#include "flexteach/belt/belt_model.hpp"
#include "flexteach/common/validate.hpp"

namespace flexteach::identification::detail {

namespace {

constexpr double kModeStep = 1e-6;  // central-difference step in x for the modal gradients

std::string channelNames(const FrfPrepared& d) {
  std::string list;
  for (std::size_t i = 0; i < d.channels.size(); ++i) {
    list += (i == 0 ? "" : (i + 1 == d.channels.size() ? " and " : ", ")) +
            std::string(frfChannelName(d.channels[i].channel));
  }
  return "the " + list + (d.channels.size() == 1 ? " channel" : " channels");
}

// f_r, ζ_r, f_a, ζ_a of a parameter set (f in Hz); f_r, ζ_r NaN without a belt mode.
std::optional<Eigen::Vector4d> modes(const belt::BeltParams& p) {
  auto m = belt::makeBeltModel(p);
  if (!m) return std::nullopt;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  return Eigen::Vector4d(m->has_belt_mode ? m->resonance_hz : nan,
                         m->has_belt_mode ? m->resonance_zeta : nan,
                         std::sqrt(p.K_L / p.J_L) / (2.0 * std::numbers::pi),
                         p.D_L / (2.0 * std::sqrt(p.K_L * p.J_L)));
}

// The identified parameters (values, bounds, at_bound with its warning) and the active entries
// of x: parameters at a bound are held there for the statistics (their column is ~0).
void identifiedParams(FitFrfResult& out, const std::vector<ParamMap>& maps,
                      const FitFrfParams& params, const Eigen::VectorXd& x,
                      std::vector<Eigen::Index>& active) {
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
      out.names.emplace_back(beltParamName(ip.param));
    }
    out.identified.push_back(ip);
  }
}

}  // namespace

Result<FrfStats> frfStatistics(FitFrfResult& out, const FrfProblem& problem,
                               const FrfPrepared& data, const FitFrfParams& params,
                               const Eigen::VectorXd& x, const Eigen::MatrixXd& J,
                               const Eigen::VectorXd& resid) {
  const auto& maps = problem.maps();
  const auto p_count = static_cast<Eigen::Index>(x.size());
  FrfStats st;
  identifiedParams(out, maps, params, x, st.active);
  if (data.fit_delay) {
    st.active.push_back(p_count - 1);
    out.names.emplace_back("delay");
  }
  const auto m = static_cast<Eigen::Index>(st.active.size());
  const auto dof = static_cast<double>(resid.size() - m);
  out.sigma = dof > 0 ? std::sqrt(resid.squaredNorm() / dof) : 0.0;
  out.t_quantile = tQuantile975(std::max(dof, 1.0));
  out.correlation = Eigen::MatrixXd::Identity(m, m);
  if (m == 0) return st;

  Eigen::MatrixXd Ja(J.rows(), m);
  for (Eigen::Index j = 0; j < m; ++j) Ja.col(j) = J.col(st.active[static_cast<std::size_t>(j)]);
  const JacobianSvd jsvd = analyseJacobian(Ja);
  out.condition_number = jsvd.condition_number;
  if (jsvd.smin < params.rank_tolerance * jsvd.smax) {
    return fail(ErrorCode::kInfeasible,
                "not identifiable from " + channelNames(data) + ": " +
                    nullDirectionNames(jsvd, out.names) +
                    " (the Jacobian is rank deficient: relative singular value " +
                    formatNumber(jsvd.smax > 0 ? jsvd.smin / jsvd.smax : 0.0) +
                    " < rank_tolerance " + formatNumber(params.rank_tolerance) +
                    "); fix one of them at its project value, or add another channel");
  }
  st.cov_x = covarianceOf(jsvd, out.sigma);
  // Delta method: dp/dx per active entry (delay: T, its unit is samples).
  Eigen::VectorXd g(m);
  for (Eigen::Index j = 0; j < m; ++j) {
    const Eigen::Index c = st.active[static_cast<std::size_t>(j)];
    g[j] = (data.fit_delay && c == p_count - 1)
               ? data.T
               : maps[static_cast<std::size_t>(c)].derivative(x[c]);
  }
  const Eigen::MatrixXd cov_p = g.asDiagonal() * st.cov_x * g.asDiagonal();
  out.correlation = correlationOf(cov_p);
  for (Eigen::Index j = 0; j < m; ++j) {
    const Eigen::Index c = st.active[static_cast<std::size_t>(j)];
    const double se = std::sqrt(std::max(cov_p(j, j), 0.0));
    if (data.fit_delay && c == p_count - 1) {
      out.delay_std_error = se;
      continue;
    }
    IdentifiedParam& ip = out.identified[static_cast<std::size_t>(c)];
    ip.std_error = se;
    ip.ci_low = ip.value - out.t_quantile * se;
    ip.ci_high = ip.value + out.t_quantile * se;
    if (se > ip.value) {
      out.warnings.push_back(
          {"poorly_determined", std::string(beltParamName(ip.param)) +
                                    " is poorly determined by this FRF: standard error " +
                                    formatNumber(se) + " > value " + formatNumber(ip.value)});
    }
  }
  return st;
}

Result<void> frfModes(FitFrfResult& out, const FrfProblem& problem, const Eigen::VectorXd& x,
                      const FrfStats& stats) {
  const auto v = modes(out.params);
  if (!v) return fail(ErrorCode::kInternal, "the fitted model is invalid");
  out.has_resonance = std::isfinite((*v)[0]);
  if (!out.has_resonance) {
    out.warnings.push_back({"no_resonance",
                            "the fitted model has no complex pole pair (overdamped belt): no "
                            "resonance frequency"});
  }
  // Var(q) = ∇q Cov_x ∇qᵀ with ∇q by central differences in x.
  const auto m = static_cast<Eigen::Index>(stats.active.size());
  Eigen::MatrixXd G = Eigen::MatrixXd::Zero(4, m);
  for (Eigen::Index j = 0; j < m; ++j) {
    const Eigen::Index c = stats.active[static_cast<std::size_t>(j)];
    Eigen::VectorXd xp = x, xm = x;
    xp[c] += kModeStep;
    xm[c] -= kModeStep;
    const auto vp = modes(problem.paramsAt(xp)), vm = modes(problem.paramsAt(xm));
    if (vp && vm) G.col(j) = (*vp - *vm) / (2.0 * kModeStep);
  }
  Eigen::Vector4d var = Eigen::Vector4d::Zero();
  if (m > 0) var = (G * stats.cov_x * G.transpose()).diagonal();
  ModalEstimate* targets[4] = {&out.resonance_hz, &out.resonance_zeta, &out.antiresonance_hz,
                               &out.antiresonance_zeta};
  for (int k = 0; k < 4; ++k) {
    ModalEstimate& e = *targets[k];
    e.value = (*v)[k];
    e.std_error = std::isfinite(var[k]) ? std::sqrt(std::max(var[k], 0.0)) : e.value;
    e.ci_low = e.value - out.t_quantile * e.std_error;
    e.ci_high = e.value + out.t_quantile * e.std_error;
  }
  return {};
}

}  // namespace flexteach::identification::detail
