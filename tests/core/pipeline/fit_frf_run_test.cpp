// pipeline::frfDataFromEstimate (the one mapping from excitation's estimate to fitFrf's data),
// the fit's JSON and compareFits on hand-made inputs.

#include "flexteach/pipeline/fit_frf_run.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>

#include <nlohmann/json.hpp>

namespace flexteach::pipeline {
namespace {

using identification::BeltParam;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

excitation::FrfChannel channel(double scale, double gamma2) {
  excitation::FrfChannel c;
  c.H = Eigen::VectorXcd::Constant(3, std::complex<double>(scale, -scale));
  c.coherence = Eigen::VectorXd::Constant(3, gamma2);
  return c;
}

excitation::Frf estimate(std::size_t channels, bool ratio) {
  excitation::Frf f;
  f.f_hz = Eigen::Vector3d(10.0, 20.0, 30.0);
  f.lines = {1, 2, 3};
  for (std::size_t i = 0; i < channels; ++i) {
    const auto x = static_cast<double>(i);
    f.channels.push_back(channel(1.0 + x, 0.9 - 0.1 * x));
  }
  if (ratio) f.ratio = channel(0.5, 0.95);
  f.averages = 6;
  return f;
}

TEST(FrfDataFromEstimate, MapsMotorLoadRatioCoherenceAndAverages) {
  auto d = frfDataFromEstimate(estimate(2, true), 0.25e-3);
  ASSERT_TRUE(d) << d.error().message;
  EXPECT_EQ(d->T, 0.25e-3);
  EXPECT_EQ(d->f_hz.size(), 3);
  ASSERT_TRUE(d->motor && d->load && d->ratio);
  EXPECT_EQ(d->motor->H[0], std::complex<double>(1.0, -1.0));
  EXPECT_EQ(d->load->H[2], std::complex<double>(2.0, -2.0));
  EXPECT_EQ(d->ratio->H[1], std::complex<double>(0.5, -0.5));
  EXPECT_DOUBLE_EQ((*d->load->coherence)[1], 0.8);
  EXPECT_DOUBLE_EQ((*d->ratio->coherence)[0], 0.95);
  EXPECT_EQ(*d->motor->averages, 6.0);
  EXPECT_EQ(*d->ratio->averages, 6.0);
}

TEST(FrfDataFromEstimate, RolesSwapSkipAndRejectChannels) {
  FrfChannelRoles swapped;
  swapped.motor = 1;
  swapped.load = 0;
  swapped.ratio = false;
  auto d = frfDataFromEstimate(estimate(2, true), 1e-3, swapped);
  ASSERT_TRUE(d);
  EXPECT_EQ(d->motor->H[0], std::complex<double>(2.0, -2.0));
  EXPECT_FALSE(d->ratio);

  auto one = frfDataFromEstimate(estimate(1, false), 1e-3);  // default load role absent: skipped
  ASSERT_TRUE(one) << one.error().message;
  EXPECT_TRUE(one->motor);
  EXPECT_FALSE(one->load);

  FrfChannelRoles named;
  named.load = 4;
  auto bad = frfDataFromEstimate(estimate(2, false), 1e-3, named);
  ASSERT_FALSE(bad);
  EXPECT_NE(bad.error().message.find("roles.load"), std::string::npos) << bad.error().message;

  auto t = frfDataFromEstimate(estimate(2, false), 0.0);
  ASSERT_FALSE(t);
  EXPECT_NE(t.error().message.find("T must"), std::string::npos);

  excitation::Frf zero = estimate(2, false);
  zero.averages = 0;
  auto a = frfDataFromEstimate(zero, 1e-3);
  ASSERT_FALSE(a);
  EXPECT_NE(a.error().message.find("frf.averages"), std::string::npos);

  excitation::Frf short_channel = estimate(2, false);
  short_channel.channels[1].H.resize(2);
  auto s = frfDataFromEstimate(short_channel, 1e-3);
  ASSERT_FALSE(s);
  EXPECT_NE(s.error().message.find("frf.f_hz"), std::string::npos) << s.error().message;

  FrfChannelRoles none;
  none.motor.reset();
  none.load.reset();
  auto n = frfDataFromEstimate(estimate(2, true), 1e-3, none);
  ASSERT_TRUE(n);  // the ratio alone
  none.ratio = false;
  EXPECT_FALSE(frfDataFromEstimate(estimate(2, true), 1e-3, none));
}

identification::IdentifiedParam param(BeltParam p, double v, double se) {
  identification::IdentifiedParam q;
  q.param = p;
  q.value = v;
  q.initial = v;
  q.std_error = se;
  q.ci_low = v - 2 * se;
  q.ci_high = v + 2 * se;
  return q;
}

TEST(CompareFits, RowsDifferencesOverlapAndJson) {
  identification::FitFrfResult f;
  f.params.K_L = 10.0;
  f.params.J_L = 2e-5;
  f.identified = {param(BeltParam::kJ_L, 2e-5, 1e-7), param(BeltParam::kK_L, 10.0, 0.05)};
  f.delay_s = 2.5e-4;
  f.delay_std_error = 1e-6;
  f.t_quantile = 2.0;
  f.antiresonance_hz = {112.5, 0.1, 112.3, 112.7};
  f.resonance_hz = {170.0, 0.2, 169.6, 170.4};
  f.resonance_zeta = {kNaN, kNaN, kNaN, kNaN};
  identification::IdentifyResult t;
  t.params.K_L = 10.2;
  t.params.J_L = 2e-5;
  t.identified = {param(BeltParam::kJ_L, 2e-5, 2e-7), param(BeltParam::kK_L, 10.2, 0.02),
                  param(BeltParam::kD_L, 5e-4, 1e-5)};
  t.names = {"J_L", "K_L", "D_L", "offset"};
  t.correlation = Eigen::Matrix4d::Identity();
  t.offset_s = 2.47e-4;
  t.offset_std_error = 2e-6;
  t.t_quantile = 2.0;
  auto c = compareFits(f, t);
  ASSERT_TRUE(c) << c.error().message;
  ASSERT_EQ(c->rows.size(), 6u);  // J_L, K_L, D_L, delay, antiresonance, resonance
  EXPECT_EQ(c->rows[0].name, "J_L");
  EXPECT_EQ(c->rows[1].name, "K_L");
  EXPECT_NEAR(c->rows[1].relative_difference, (10.0 - 10.2) / 10.2, 1e-15);
  EXPECT_FALSE(c->rows[1].intervals_overlap);  // [9.9, 10.1] vs [10.16, 10.24]
  EXPECT_EQ(c->rows[2].name, "D_L");           // free in the time fit only: the FRF fit's fixed
  EXPECT_EQ(c->rows[2].frf_std_error, 0.0);    // value, SE 0
  EXPECT_EQ(c->rows[3].name, "delay");
  EXPECT_TRUE(c->rows[3].intervals_overlap);
  const auto& a = c->rows[4];
  EXPECT_NEAR(a.time_value, std::sqrt(10.2 / 2e-5) / (2 * std::numbers::pi), 1e-9);
  // Uncorrelated: (σ_f/f)² = ¼((0.02/10.2)² + (2e-7/2e-5)²).
  EXPECT_NEAR(a.time_std_error / a.time_value, 0.5 * std::hypot(0.02 / 10.2, 2e-7 / 2e-5), 1e-12);
  EXPECT_GT(c->rows[5].time_value, 0.0);
  EXPECT_TRUE(std::isnan(c->rows[5].time_std_error));
  EXPECT_NEAR(c->max_relative_difference, 0.2 / 10.2, 1e-12);
  const nlohmann::json j = toJson(*c);
  EXPECT_EQ(j["rows"][1]["name"], "K_L");
  EXPECT_TRUE(j["rows"][5]["time"]["std_error"].is_null());
  EXPECT_NE(formatComparison(*c).find("antiresonance_hz"), std::string::npos);

  const nlohmann::json fj = toJson(f);
  EXPECT_EQ(fj["parameters"][1]["name"], "K_L");
  EXPECT_DOUBLE_EQ(fj["antiresonance"]["hz"]["ci95"][0].get<double>(), 112.3);
  EXPECT_TRUE(fj["resonance"]["zeta"]["value"].is_null());
  EXPECT_TRUE(fj["noise_band"]["within_2_bands"].is_null());
}

}  // namespace
}  // namespace flexteach::pipeline
