// Partial fractions of N/D (simple and repeated poles) and the step response built on them.

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "flexteach/common/validate.hpp"
#include "flexteach/lti/transfer_function.hpp"
#include "internal.hpp"

namespace flexteach::lti {

namespace {

struct Cluster {
  Complex sum = 0.0;
  std::vector<std::size_t> members;
  double radius = 0.0;  // the tolerance the members were accepted with
  [[nodiscard]] Complex center() const { return sum / static_cast<double>(members.size()); }
};

// Groups the roots into distinct poles. A group of m roots is one m-fold pole when every member
// lies within max(cluster_tol, kScatter·ε^(1/m))·max(1, |mean|) of the mean: rounding scatters
// an m-fold root over a circle of radius ~ε^(1/m) (1e-8 for m = 2, 6e-6 for 3, 1e-4 for 4), which
// a fixed tolerance cannot cover for every m without merging distinct poles of low multiplicity.
// Each root is tried with its m − 1 nearest unassigned neighbours, largest m first. The
// scatter rule applies up to m = 4; larger groups merge only within cluster_tol.
std::vector<Cluster> clusterPoles(const std::vector<Complex>& poles, double cluster_tol) {
  constexpr double kScatter = 10.0;
  // Beyond 4 the scatter radius (7e-3 for m = 5) would merge distinct poles; H = γ⁴/(s+γ)⁴ needs 4.
  constexpr std::size_t kMaxScatterMultiplicity = 4;
  const double eps = std::numeric_limits<double>::epsilon();
  const std::size_t n = poles.size();
  std::vector<bool> assigned(n, false);
  std::vector<Cluster> clusters;
  std::vector<std::pair<double, std::size_t>> near;
  for (std::size_t i = 0; i < n; ++i) {
    if (assigned[i]) continue;
    near.clear();
    for (std::size_t j = 0; j < n; ++j)
      if (!assigned[j]) near.emplace_back(std::abs(poles[j] - poles[i]), j);
    std::sort(near.begin(), near.end());
    Cluster chosen{poles[i], {i}, 0.0};
    for (std::size_t m = near.size(); m >= 2; --m) {
      Complex sum = 0.0;
      for (std::size_t k = 0; k < m; ++k) sum += poles[near[k].second];
      const Complex mean = sum / static_cast<double>(m);
      const double scatter = m <= kMaxScatterMultiplicity
                                 ? kScatter * std::pow(eps, 1.0 / static_cast<double>(m))
                                 : 0.0;
      const double tol = std::max(cluster_tol, scatter) * std::max(1.0, std::abs(mean));
      bool inside = true;
      for (std::size_t k = 0; k < m && inside; ++k)
        inside = std::abs(poles[near[k].second] - mean) <= tol;
      if (!inside) continue;
      chosen = Cluster{sum, {}, tol};
      for (std::size_t k = 0; k < m; ++k) chosen.members.push_back(near[k].second);
      break;
    }
    for (std::size_t k : chosen.members) assigned[k] = true;
    clusters.push_back(std::move(chosen));
  }
  return clusters;
}

// Taylor coefficients of N around p: N(p + h) = Σ out[k] hᵏ, k < count (repeated synthetic
// division, which is exact in exact arithmetic and needs no derivatives of high order).
std::vector<Complex> shiftedCoefficients(const Polynomial& n, Complex p, int count) {
  std::vector<Complex> work(n.coefficients().begin(), n.coefficients().end());
  std::vector<Complex> out(static_cast<std::size_t>(count), Complex(0.0));
  for (int k = 0; k < count && !work.empty(); ++k) {
    // Divide work by (s − p): the remainder is the next Taylor coefficient.
    Complex acc = 0.0;
    for (std::size_t i = work.size(); i-- > 0;) {
      const Complex next = acc * p + work[i];
      work[i] = acc;
      acc = next;
    }
    out[static_cast<std::size_t>(k)] = acc;
    work.pop_back();  // the quotient is work[0 .. size−2]; the top entry is now 0
  }
  return out;
}

// Coefficients of the principal part of N/D at a pole p of multiplicity m, where D = lead ·
// (s − p)^m · Π (s − r_j) over the other roots: the Taylor coefficients of
// φ(s) = N(s) / (lead · Π (s − r_j)) at p. coeffs[i] multiplies 1/(s − p)^{i+1}, i.e. is φ's
// Taylor coefficient of order m − 1 − i. Working from the roots rather than from D's
// coefficients keeps the result accurate when the poles span many decades.
std::vector<Complex> principalPart(const Polynomial& n, double lead, Complex p, int m,
                                   const std::vector<Complex>& others) {
  const auto um = static_cast<std::size_t>(m);
  std::vector<Complex> series = shiftedCoefficients(n, p, m);
  std::vector<Complex> factor(um), product(um);
  for (const Complex& r : others) {
    // 1/(d + h) = Σ (−1)ᵏ hᵏ / d^{k+1}
    const Complex d = p - r;
    Complex term = 1.0 / d;
    for (std::size_t k = 0; k < um; ++k) {
      factor[k] = term;
      term *= -1.0 / d;
    }
    for (std::size_t k = 0; k < um; ++k) {
      Complex acc = 0.0;
      for (std::size_t j = 0; j <= k; ++j) acc += series[j] * factor[k - j];
      product[k] = acc;
    }
    series.swap(product);
  }
  std::vector<Complex> coeffs(um);
  for (std::size_t i = 0; i < um; ++i) coeffs[i] = series[um - 1 - i] / lead;
  return coeffs;
}

}  // namespace

double PartialFractions::evaluate(double t, int derivative) const {
  if (derivative < 0 || std::isnan(t)) return std::numeric_limits<double>::quiet_NaN();
  if (t < 0.0) return 0.0;
  double total = 0.0;
  for (const PoleTerm& term : terms) {
    const Complex p = term.pole;
    const int m = static_cast<int>(term.coeffs.size());
    // d^d/dt^d [e^{pt} P(t)] = e^{pt} Σ_j C(d, j) p^{d−j} P^{(j)}(t), P(t) = Σ c_i tⁱ/i!,
    // P^{(j)}(t) = Σ_k c_{k+j} tᵏ/k! by Horner.
    Complex sum = 0.0;
    double binom = 1.0;
    for (int j = 0; j <= derivative && j < m; ++j) {
      Complex pj = 0.0;
      for (int k = m - 1 - j; k >= 0; --k)
        pj = term.coeffs[static_cast<std::size_t>(k + j)] + pj * (t / (k + 1));
      Complex power = 1.0;
      for (int e = 0; e < derivative - j; ++e) power *= p;
      sum += binom * power * pj;
      binom = binom * (derivative - j) / (j + 1);
    }
    total += (std::exp(p * t) * sum).real();
  }
  return total;
}

Result<PartialFractions> partialFractions(const Polynomial& num, const Polynomial& den,
                                          double cluster_tol) {
  if (auto ok = detail::requireFiniteCoefficients(num, "partialFractions: numerator"); !ok)
    return fail(ok.error());
  if (auto ok = detail::requireNonZeroPolynomial(den, "partialFractions: denominator"); !ok)
    return fail(ok.error());
  if (auto ok = requireNonNegative("partialFractions: cluster_tol", cluster_tol, ""); !ok)
    return fail(ok.error());
  const int n = den.degree();
  if (num.degree() > n) {
    return fail(ErrorCode::kInvalidArgument,
                "partialFractions: N/D must be proper, got numerator degree " +
                    std::to_string(num.degree()) + " > denominator degree " + std::to_string(n));
  }

  PartialFractions pf;
  Polynomial rest = num;
  if (num.degree() == n) {
    pf.direct = num.leading() / den.leading();
    // N − direct·D with its sⁿ coefficient exactly zero rather than a rounding residue.
    std::vector<double> c(static_cast<std::size_t>(n), 0.0);
    for (int i = 0; i < n; ++i)
      c[static_cast<std::size_t>(i)] = num.coefficient(i) - pf.direct * den.coefficient(i);
    rest = Polynomial(std::move(c));
  }
  if (rest.degree() < 0) return pf;

  auto poles = den.roots();
  if (!poles) return fail(poles.error().withContext("partialFractions"));

  const std::vector<Cluster> clusters = clusterPoles(*poles, cluster_tol);
  std::vector<Complex> others;
  for (const Cluster& c : clusters) {
    Complex p = c.center();
    // A cluster straddling the real axis (a repeated real pole split by rounding) is real.
    if (c.members.size() > 1 && std::abs(p.imag()) <= c.radius) p.imag(0.0);
    others.clear();
    for (std::size_t i = 0; i < poles->size(); ++i)
      if (std::find(c.members.begin(), c.members.end(), i) == c.members.end())
        others.push_back((*poles)[i]);
    const int m = static_cast<int>(c.members.size());
    PoleTerm term{p, m, principalPart(rest, den.leading(), p, m, others)};
    if (p.imag() == 0.0)
      for (Complex& x : term.coeffs) x.imag(0.0);
    pf.terms.push_back(std::move(term));
  }

  // Make the terms of conjugate clusters exact conjugates so the sum is real by construction.
  for (const PoleTerm& up : pf.terms) {
    if (up.pole.imag() <= 0.0) continue;
    PoleTerm* match = nullptr;
    double best = std::numeric_limits<double>::infinity();
    for (PoleTerm& low : pf.terms) {
      if (low.pole.imag() >= 0.0 || low.multiplicity != up.multiplicity) continue;
      const double d = std::abs(low.pole - std::conj(up.pole));
      if (d < best) {
        best = d;
        match = &low;
      }
    }
    if (match == nullptr) continue;
    match->pole = std::conj(up.pole);
    for (std::size_t i = 0; i < up.coeffs.size(); ++i) match->coeffs[i] = std::conj(up.coeffs[i]);
  }
  return pf;
}

double StepResponse::value(double t, int derivative) const {
  if (derivative < 0 || std::isnan(t)) return std::numeric_limits<double>::quiet_NaN();
  if (t < 0.0) return 0.0;
  const double modal = modes.evaluate(t, derivative);
  return derivative == 0 ? dc_gain + modal : modal;
}

Result<StepResponse> stepResponse(const TransferFunction& g) {
  if (auto ok = detail::requireFiniteCoefficients(g.num, "stepResponse: numerator"); !ok)
    return fail(ok.error());
  if (auto ok = detail::requireNonZeroPolynomial(g.den, "stepResponse: denominator"); !ok)
    return fail(ok.error());
  const int n = g.den.degree();
  if (g.num.degree() > n) {
    return fail(ErrorCode::kInvalidArgument,
                "stepResponse: G must be proper, got numerator degree " +
                    std::to_string(g.num.degree()) + " > denominator degree " + std::to_string(n));
  }
  if (g.den.coefficient(0) == 0.0) {
    return fail(ErrorCode::kInvalidArgument,
                "stepResponse: D(0) must be nonzero (G has a pole at s = 0, so its step response "
                "has no finite final value)");
  }
  StepResponse sr;
  sr.dc_gain = g.dcGain();
  // (G(s) − G(0))/s = M/D with M = (N − G(0)·D)/s: the constant term of N − G(0)·D is zero by
  // construction, so the division by s is exact (drop it, shift the rest).
  std::vector<double> m(static_cast<std::size_t>(std::max(n, 0)), 0.0);
  for (int i = 0; i < n; ++i)
    m[static_cast<std::size_t>(i)] =
        g.num.coefficient(i + 1) - sr.dc_gain * g.den.coefficient(i + 1);
  auto modes = partialFractions(Polynomial(std::move(m)), g.den);
  if (!modes) return fail(modes.error().withContext("stepResponse"));
  sr.modes = std::move(*modes);
  return sr;
}

}  // namespace flexteach::lti
