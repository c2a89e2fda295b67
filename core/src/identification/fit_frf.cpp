// fitFrf: the minimisation and the fitted channels (the statistics: fit_frf_statistics.cpp).

#include "flexteach/identification/fit_frf.hpp"
#include "flexteach/common/demand.hpp"

#include <cmath>
#include <limits>
#include <string>

#include "fit_frf_problem.hpp"
#include "flexteach/common/validate.hpp"

namespace flexteach::identification {

namespace {

using detail::FrfPrepared;
using detail::FrfProblem;

Error cancelled() { return Error{ErrorCode::kCancelled, "FRF fit cancelled"}; }

struct Minimum {
  Eigen::VectorXd x;
  Eigen::LevenbergMarquardtSpace::Status status = Eigen::LevenbergMarquardtSpace::NotStarted;
  Eigen::Index iterations = 0, nfev = 0;
  std::size_t start = 0;  // index of the winning start
};

// Levenberg–Marquardt from every start; the lowest final cost wins.
Result<Minimum> minimise(FrfProblem& problem, const std::vector<Eigen::VectorXd>& starts,
                         const FitFrfParams& params) {
  detail::LmFunctor<FrfProblem> functor(&problem);
  Minimum best;
  double best_norm = std::numeric_limits<double>::infinity();
  for (std::size_t k = 0; k < starts.size(); ++k) {
    Eigen::LevenbergMarquardt<detail::LmFunctor<FrfProblem>> lm(functor);
    lm.setMaxfev(params.max_evaluations > 0 ? params.max_evaluations
                                            : 400 * (problem.inputs() + 1));
    lm.setXtol(1e-10);
    lm.setFtol(1e-12);
    lm.setFactor(1.0);  // θ is a log: a first step of about e^±1
    Eigen::VectorXd xi = starts[k];
    const auto st = lm.minimize(xi);
    if (problem.cancelled()) return fail(cancelled());
    if (lm.fnorm() < best_norm) {
      best_norm = lm.fnorm();
      best = Minimum{xi, st, lm.iterations(), lm.nfev(), k};
    }
  }
  using namespace Eigen::LevenbergMarquardtSpace;
  if (best.status == TooManyFunctionEvaluation) {
    return fail(ErrorCode::kNotConverged,
                "the FRF fit did not converge within " + std::to_string(best.nfev) +
                    " evaluations; check the channels, the units (rad/rad) and the start");
  }
  if (best.status == ImproperInputParameters || best.status == UserAsked ||
      best.status == NotStarted) {
    return FLEXTEACH_BUG("Levenberg–Marquardt refused its input");
  }
  return best;
}

// The measured and modelled channels, their residuals and the noise-band check.
void fillChannels(FitFrfResult& out, const FrfProblem& problem, const FrfPrepared& data,
                  const detail::FrfResponse& resp, const FitFrfParams& params) {
  std::size_t inside = 0, counted = 0;
  for (const detail::FrfFitChannel& c : data.channels) {
    FrfChannelFit f;
    f.channel = c.channel;
    f.measured = c.measured;
    f.model = problem.channelModel(resp, c, out.delay_s);
    f.log_residual = f.measured.cwiseQuotient(f.model).array().log().matrix();
    f.weight = c.weight;
    double ss_mag = 0.0, ss_phase = 0.0;
    for (Eigen::Index i : c.lines) {
      ss_mag += f.log_residual[i].real() * f.log_residual[i].real();
      ss_phase += f.log_residual[i].imag() * f.log_residual[i].imag();
    }
    const auto k = static_cast<double>(std::max<std::size_t>(c.lines.size(), 1));
    f.rms_log_magnitude = std::sqrt(ss_mag / k);
    f.rms_phase_rad = std::sqrt(ss_phase / k);
    if (c.eps.size() > 0) {
      f.noise_band = c.sigma.size() > 0
                         ? Eigen::VectorXd(c.sigma / std::sqrt(2.0))
                         : Eigen::VectorXd(c.eps.cwiseProduct(f.measured.cwiseAbs()));
      std::size_t in = 0;
      for (Eigen::Index i : c.lines) {
        if (std::abs(f.measured[i] - f.model[i]) <= 2.0 * f.noise_band[i]) ++in;
      }
      f.within_noise_band = static_cast<double>(in) / k;
      inside += in;
      counted += c.lines.size();
    }
    out.channels.push_back(std::move(f));
  }
  if (counted == 0) return;
  out.within_noise_band = static_cast<double>(inside) / static_cast<double>(counted);
  if (out.within_noise_band < params.noise_band_min_fraction) {
    out.warnings.push_back(
        {"outside_noise_band",
         "only " + formatNumber(100.0 * out.within_noise_band) +
             " % of the lines have |H_meas − H_model| within 2 noise bands (expected about "
             "86 % for a right model, at least " +
             formatNumber(100.0 * params.noise_band_min_fraction) +
             " % asked): the model does not explain the measurement within its noise (another "
             "structure, a nonlinearity, a wrong delay or band?)"});
  }
}

// New weights √2|H_model|/σ on the fixed lines of every channel with an absolute σ; false when
// no channel has one or the model at x is invalid.
bool reweight(FrfProblem& problem, FrfPrepared& data, const Eigen::VectorXd& x) {
  bool any = false;
  for (const detail::FrfFitChannel& c : data.channels) any = any || c.sigma.size() > 0;
  if (!any) return false;
  const double tau = problem.delayAt(x);
  const auto resp = problem.response(problem.paramsAt(x));
  if (!resp) return false;
  for (detail::FrfFitChannel& c : data.channels) {
    if (c.sigma.size() == 0) continue;
    const Eigen::VectorXcd model = problem.channelModel(*resp, c, tau);
    for (Eigen::Index i : c.lines) {
      c.eps[i] = c.sigma[i] / (std::sqrt(2.0) * std::abs(model[i]));
      c.weight[i] = 1.0 / c.eps[i];
    }
  }
  problem.weightsChanged();
  return true;
}

// Iteratively reweighted least squares for channels with an absolute σ (fit_frf.hpp, Method):
// each round re-evaluates the weights at the optimum and solves again from there.
Result<Minimum> reweightedMinimum(FrfProblem& problem, FrfPrepared& data, Minimum best,
                                  const FitFrfParams& params) {
  for (int round = 0; round < kFrfReweightRounds; ++round) {
    if (!reweight(problem, data, best.x)) break;
    auto next = minimise(problem, {best.x}, params);
    if (!next) return next;
    const double moved = (next->x - best.x).cwiseAbs().maxCoeff();
    next->start = best.start;
    next->iterations += best.iterations;
    best = *next;
    if (moved < 1e-7) break;
  }
  if (problem.cancelled()) return fail(cancelled());
  return best;
}

}  // namespace

Result<FitFrfResult> fitFrf(const FrfData& data, const FitFrfParams& params) {
  if (auto r = params.validate(); !r) return fail(r.error());
  auto prepared = detail::prepareFrfData(data, params);
  if (!prepared) return fail(prepared.error());
  FrfProblem problem(*prepared, params,
                     detail::makeParamMaps(params.initial, params.free, params.bounds));
  const auto starts = detail::frfStartingPoints(problem, *prepared, params);
  if (problem.cancelled()) return fail(cancelled());
  auto best = minimise(problem, starts, params);
  if (!best) return fail(best.error());
  best = reweightedMinimum(problem, *prepared, *best, params);
  if (!best) return fail(best.error());
  const Eigen::VectorXd& x = best->x;

  FitFrfResult out;
  out.converged = true;
  out.stop_reason = std::string(detail::stopReason(best->status));
  out.iterations = static_cast<int>(best->iterations);
  out.starts = starts.size();
  out.params = problem.paramsAt(x);
  out.delay_fitted = prepared->fit_delay;
  out.delay_s = problem.delayAt(x);
  out.delay_initial_s = problem.delayAt(starts[best->start]);
  out.f_hz = data.f_hz;
  out.band_lines = prepared->band_lines;
  const auto resp = problem.response(out.params);
  if (!resp) {
    if (problem.cancelled()) return fail(cancelled());
    return fail(ErrorCode::kNotConverged,
                "the FRF fit ended on an invalid model; check the channels and units");
  }
  fillChannels(out, problem, *prepared, *resp, params);
  Eigen::VectorXd resid;
  problem.residualsOf(*resp, out.delay_s, resid);
  Eigen::MatrixXd J;
  if (!problem.jacobian(x, J)) return fail(cancelled());
  out.residuals = static_cast<std::size_t>(resid.size());
  auto stats = detail::frfStatistics(out, problem, *prepared, params, x, J, resid);
  if (!stats) return fail(stats.error());
  if (auto r = detail::frfModes(out, problem, x, *stats); !r) return fail(r.error());
  out.evaluations = problem.evaluations();
  return out;
}

}  // namespace flexteach::identification
