// flexteach-cli compare-shapers, run as a user would.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "support/cli_runner.hpp"

namespace {

using flexteach::test::example;
using flexteach::test::runCli;

TEST(CliShapers, ComparesEveryMethodOnThePaperBelt) {
  auto r = runCli("compare-shapers " + example("paper-belt.json") + " --points 11");
  ASSERT_EQ(r.status, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  ASSERT_EQ(j["rows"].size(), 6u);
  EXPECT_EQ(j["rows"][0]["method"], "none");
  EXPECT_EQ(j["rows"][1]["method"], "feed-forward");
  EXPECT_EQ(j["rows"][2]["method"], "ZV");
  EXPECT_NEAR(j["mode_hz"].get<double>(), 389.27, 0.01);
  EXPECT_LT(j["rows"][1]["residual_vibration_rad"].get<double>(),
            j["rows"][0]["residual_vibration_rad"].get<double>());
}

TEST(CliShapers, BadOptionsExitTwo) {
  auto r = runCli("compare-shapers " + example("paper-belt.json") + " --points 4");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("compare.robustness_points must be odd in [3, 401], got 4"),
            std::string::npos)
      << r.err;
  EXPECT_EQ(runCli("compare-shapers " + example("paper-arm.json")).status, 2);
}

}  // namespace
