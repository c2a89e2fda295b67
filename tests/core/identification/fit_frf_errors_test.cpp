// fitFrf's parameter and data checks: every error names the field or the channel and index.

#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <complex>
#include <string>

#include "core/identification/frf_theory.hpp"
#include "flexteach/identification/fit_frf.hpp"

namespace flexteach::identification {
namespace {

using namespace frf_theory;

TEST(FitFrf, ParamsValidateNameTheField) {
  auto message = [](const FitFrfParams& p) {
    auto r = p.validate();
    EXPECT_FALSE(r);
    return r ? std::string() : r.error().message;
  };
  FitFrfParams p;
  EXPECT_TRUE(p.validate());
  p.f_min_hz = 100;
  p.f_max_hz = 50;
  EXPECT_NE(message(p).find("fit_frf.f_max_hz must be > f_min_hz"), std::string::npos);
  p = {};
  p.f_min_hz = -1;
  EXPECT_NE(message(p).find("fit_frf.f_min_hz"), std::string::npos);
  p = {};
  p.free = {BeltParam::kK_L, BeltParam::kK_L};
  EXPECT_NE(message(p).find("fit_frf.free lists K_L twice"), std::string::npos);
  p = {};
  p.free.clear();
  EXPECT_NE(message(p).find("fit_frf.free"), std::string::npos);
  p = {};
  p.bounds = {{BeltParam::kK_L, ParamBounds{10, 5}}};
  EXPECT_NE(message(p).find("fit_frf.bounds.K_L.upper"), std::string::npos);
  p = {};
  p.bounds = {{BeltParam::kK_L, ParamBounds{100, 200}}};
  EXPECT_NE(message(p).find("outside its bounds"), std::string::npos);
  p = {};
  p.channels = {FrfChannel::kLoad, FrfChannel::kLoad};
  EXPECT_NE(message(p).find("fit_frf.channels lists load twice"), std::string::npos);
  p = {};
  p.delay_initial_s = -1e-3;
  EXPECT_NE(message(p).find("fit_frf.delay_initial_s"), std::string::npos);
  p = {};
  p.max_delay_samples = 1e3;
  EXPECT_NE(message(p).find("fit_frf.max_delay_samples"), std::string::npos);
  p = {};
  p.rank_tolerance = 0;
  EXPECT_NE(message(p).find("fit_frf.rank_tolerance"), std::string::npos);
  p = {};
  p.noise_band_min_fraction = 1.5;
  EXPECT_NE(message(p).find("fit_frf.noise_band_min_fraction"), std::string::npos);
  p = {};
  p.max_evaluations = -1;
  EXPECT_NE(message(p).find("fit_frf.max_evaluations"), std::string::npos);
  p = {};
  p.initial.J_L = -1;
  EXPECT_NE(message(p).find("drive.J_L"), std::string::npos);
  EXPECT_EQ(frfChannelName(FrfChannel::kRatio), "ratio");
}

TEST(FitFrf, BadDataGiveClearErrors) {
  const BeltParams truth = paperBelt();
  const FrfData good = makeData(truth);
  auto error = [](const FrfData& d, const FitFrfParams& p = {}) {
    auto r = fitFrf(d, p);
    EXPECT_FALSE(r);
    if (r) return std::string();
    EXPECT_EQ(r.error().code, ErrorCode::kInvalidArgument) << r.error().message;
    return r.error().message;
  };
  auto has = [](const std::string& m, const char* what) {
    EXPECT_NE(m.find(what), std::string::npos) << "'" << what << "' not in: " << m;
  };
  FrfData d = good;
  d.motor.reset();
  d.load.reset();
  has(error(d), "no channel");
  d = good;
  d.load.reset();
  FitFrfParams p;
  p.channels = {FrfChannel::kLoad};
  has(error(d, p), "load channel");
  p.channels = {FrfChannel::kRatio};
  has(error(d, p), "nor both motor and load");
  d = good;
  d.load->H.conservativeResize(10);
  has(error(d), "data.load.H has 10 lines but f_hz has 200");
  d = good;
  d.load->H[5] = cd(std::nan(""), 0);
  has(error(d), "data.load.H[5] must be finite");
  d = good;
  d.motor->H[7] = 0.0;
  has(error(d), "data.motor.H[7]");
  d = good;
  d.motor->coherence = Eigen::VectorXd::Constant(200, 0.9);
  d.load->coherence = Eigen::VectorXd::Constant(200, 0.9);
  (*d.motor->coherence)[3] = 1.2;
  has(error(d), "data.motor.coherence[3] must be in [0, 1]");
  (*d.motor->coherence)[3] = std::nan("");
  has(error(d), "data.motor.coherence[3]");
  d.motor->coherence.reset();
  has(error(d), "coherence is given for load but not for motor");
  d = good;
  d.motor->averages = 0.5;
  has(error(d), "data.motor.averages must be finite and >= 1");
  d = good;
  d.f_hz[4] = d.f_hz[3];
  has(error(d), "not strictly increasing at line 4");
  d = good;
  d.f_hz[0] = 0.0;
  has(error(d), "data.f_hz[0] must be finite and > 0");
  d = good;
  d.f_hz[199] = 2100.0;
  has(error(d), "above the Nyquist frequency 2000 Hz");
  d = good;
  d.T = 0;
  has(error(d), "data.T");
  p = {};
  p.f_min_hz = 1700;
  has(error(good, p), "too few lines to fit");
}

TEST(FitFrf, Cancel) {
  std::atomic<bool> cancel{true};
  FitFrfParams p;
  p.cancel = &cancel;
  auto r = fitFrf(makeData(paperBelt()), p);
  ASSERT_FALSE(r);
  EXPECT_EQ(r.error().code, ErrorCode::kCancelled);
}

}  // namespace
}  // namespace flexteach::identification
