#include <cmath>
#include <memory>
#include <nlohmann/json.hpp>
#include <sstream>

#include "commands.hpp"
#include "flexteach/common/validate.hpp"
#include "flexteach/laplace/hosono.hpp"
#include "flexteach/laplace/rational.hpp"
#include "flexteach/laplace/talbot.hpp"

namespace flexteach::cli {

namespace {

struct IltOptions {
  std::string num, den, t, method = "hosono";
  double delay = 0.0, a = 12.0;
  int k = 20, m = 15, M = 24;
};

// Parses numbers separated by blanks or commas; kParse naming the option and the bad token.
Result<std::vector<double>> parseList(const std::string& option, const std::string& text) {
  std::string s = text;
  for (char& c : s) {
    if (c == ',') c = ' ';
  }
  std::istringstream in(s);
  std::vector<double> out;
  std::string token;
  while (in >> token) {
    std::size_t used = 0;
    double v = 0.0;
    try {
      v = std::stod(token, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    if (used != token.size() || !std::isfinite(v)) {
      return fail(ErrorCode::kParse,
                  option + " must be a list of finite numbers, got \"" + token + "\"");
    }
    out.push_back(v);
  }
  if (out.empty()) return fail(ErrorCode::kParse, option + " must not be empty");
  return out;
}

// An options error of the core ("ilt.k must be in [1, 65536], got …", the ranges of a project's
// ilt section) with the option the user typed in front: "--k: ilt.k must be …".
int reportOptionError(const Error& e) {
  std::string option;
  if (e.field.rfind("ilt.", 0) == 0) option = "--" + e.field.substr(4);  // ilt.k → --k
  return reportError(option.empty() ? e : e.withContext(option));
}

int run(const IltOptions& o) {
  auto num = parseList("--num", o.num);
  if (!num) return reportError(num.error());
  auto den = parseList("--den", o.den);
  if (!den) return reportError(den.error());
  auto t = parseList("--t", o.t);
  if (!t) return reportError(t.error());
  laplace::RationalParams params{*num, *den, o.delay};
  if (auto v = params.validate(); !v) return reportError(v.error());
  laplace::Inverter invert;
  if (o.method == "hosono") {
    laplace::HosonoOptions h;
    h.a = o.a;
    h.k = o.k;
    h.m = o.m;
    if (auto v = h.validate(); !v) return reportOptionError(v.error());
    invert = [h](const laplace::Transform& F, const std::vector<double>& ts) {
      return laplace::hosonoInvert(F, ts, h);
    };
  } else if (o.method == "talbot") {
    laplace::TalbotOptions tb;
    tb.M = o.M;
    if (auto v = tb.validate(); !v) return reportOptionError(v.error());
    invert = [tb](const laplace::Transform& F, const std::vector<double>& ts) {
      return laplace::talbotInvert(F, ts, tb);
    };
  } else {
    return reportError(Error{ErrorCode::kInvalidArgument,
                             "--method must be hosono or talbot, got \"" + o.method + "\""});
  }
  // Unstable F: the abscissa is shifted right of the poles (rational.hpp, invertRational).
  auto r = laplace::invertRational(params, *t, invert);
  if (!r) return reportError(r.error());
  nlohmann::json tj = nlohmann::json::array(), fj = nlohmann::json::array(),
                 ej = nlohmann::json::array();
  for (const auto& p : r->result.points) {
    tj.push_back(p.t);
    fj.push_back(p.f);
    ej.push_back(p.error_estimate);
  }
  nlohmann::json report{
      {"method", o.method}, {"t", tj}, {"f", fj}, {"error_estimate", ej}, {"shift", r->shift}};
  if (o.method == "hosono") {
    report["a"] = o.a;
    report["k"] = o.k;
    report["m"] = o.m;
  } else {
    report["M"] = o.M;
  }
  printJson(report);
  return kExitOk;
}

}  // namespace

void registerIlt(CLI::App& app, Action& action) {
  auto opts = std::make_shared<IltOptions>();
  CLI::App* cmd = app.add_subcommand(
      "ilt",
      "Numerical inverse Laplace transform of F(s) = e^(−s·delay)·num(s)/den(s) (strictly "
      "proper; coefficients highest power first) at the times --t. Prints {\"t\": [s], \"f\": "
      "[...], \"error_estimate\": [...], \"shift\": c} (discretisation + truncation + round-off, "
      "absolute). An unstable F (a pole with real part σ > 0) is inverted as F(s + σ), scaled by "
      "e^(σt): shift = σ, else 0.");
  cmd->add_option("--num", opts->num, "numerator coefficients c_n … c_0, e.g. \"1\"")->required();
  cmd->add_option("--den", opts->den, "denominator coefficients d_m … d_0, e.g. \"1 1\" (s + 1)")
      ->required();
  cmd->add_option("--t", opts->t, "times [s], > 0, comma separated, e.g. 0.5,1,2")->required();
  cmd->add_option("--delay", opts->delay, "delay τ [s] >= 0 of e^(−sτ) (default 0)");
  cmd->add_option("--a", opts->a, "Hosono: contour parameter a in [1, 40] (default 12)");
  cmd->add_option("--k", opts->k,
                  "Hosono: terms before the Euler tail, in [1, 65536] (default 20)");
  cmd->add_option("--m", opts->m, "Hosono: Euler transformation order in [0, 60] (default 15)");
  cmd->add_option("--M", opts->M, "Talbot: number of nodes in [12, 80] (default 24)");
  cmd->add_option("--method", opts->method, "hosono (default) or talbot");
  cmd->callback([opts, &action] { action = [opts] { return run(*opts); }; });
}

}  // namespace flexteach::cli
