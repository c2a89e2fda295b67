// Runs `flexteach-cli arm` and `flexteach-cli ilt` as a user would: exit codes, the JSON report,
// the CSV, and the messages on bad input; and the arm pipeline in process (runArm, the project
// sections), which needs the whole core (test_arm links the arm area only).
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <numbers>
#include <string>

#include "flexteach/io/project.hpp"
#include "flexteach/pipeline/arm_report.hpp"
#include "flexteach/pipeline/run_arm.hpp"
#include "support/cli_runner.hpp"

namespace {

using flexteach::test::CliResult;
using flexteach::test::example;
using flexteach::test::runCli;

double pos(double x) { return x > 0 ? x : 0.0; }

TEST(CliArm, PayloadExampleReportsTheSwingBackAndWritesTheCsv) {
  const flexteach::test::TempDir tmp;
  const auto csv = tmp / "arm.csv";
  CliResult r = runCli("arm " + example("paper-arm-payload.json") + " --csv " + csv.string());
  ASSERT_EQ(r.status, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_TRUE(j["swing_back"].get<bool>());
  EXPECT_LT(j["hub"]["min_velocity"].get<double>(), 0.0);
  EXPECT_GT(j["hub"]["max"].get<double>(), 0.99);
  EXPECT_LT(j["forward_check_max_error"].get<double>(), 1e-4);
  EXPECT_GT(j["rigid_input_residual_vibration"].get<double>(), 1e-2);
  ASSERT_GE(j["zeros"].size(), 1u);
  EXPECT_GT(j["zeros"][0].get<double>(), 0.0);
  EXPECT_EQ(j["ilt"]["removed_poles"].size(), 3u);
  EXPECT_TRUE(j["warnings"].is_array());
  std::ifstream in(csv);
  std::string header, line;
  std::getline(in, header);
  EXPECT_EQ(header, "t,tip_target,hub,hub_vel,hub_acc,motor,tip_forward");
  std::size_t rows = 0;
  while (std::getline(in, line)) ++rows;
  EXPECT_EQ(rows, j["samples"].get<std::size_t>());
  std::filesystem::remove(csv);
}

// Every shipped arm example through the CLI: the fast path, its regions and bounds, the
// cross-check, and no warning (issue 23).
TEST(CliArm, ExamplesReportTheMethodAndTheCrossCheckWithoutWarnings) {
  for (const char* file : {"paper-arm.json", "paper-arm-payload.json"}) {
    CliResult r = runCli(std::string("arm ") + example(file));
    ASSERT_EQ(r.status, 0) << r.err;
    const auto j = nlohmann::json::parse(r.out);
    EXPECT_EQ(j["warnings"].size(), 0u) << file << ": " << j["warnings"].dump();
    EXPECT_EQ(j["method"]["name"], "residue_series");
    ASSERT_GE(j["method"]["regions"].size(), 7u);  // series, switch, series, … (three switches)
    EXPECT_EQ(j["method"]["regions"][1]["method"], "switch_integral");
    EXPECT_NEAR(j["method"]["regions"][1]["from"].get<double>(), 0.5, 1e-12);
    EXPECT_GT(j["method"]["series_terms"].get<int>(), 5);
    EXPECT_LT(j["method"]["series_tail_bound"].get<double>(), 1e-12);
    EXPECT_LT(j["method"]["error_estimate"].get<double>(), 1e-9);
    EXPECT_LT(j["hub_fast_vs_ilt"].get<double>(), 1e-6);
    EXPECT_GE(j["hub_fast_vs_ilt_points"].get<int>(), 8);
  }
  CliResult ilt = runCli("arm " + example("paper-arm.json") + " --method ilt");
  ASSERT_EQ(ilt.status, 0) << ilt.err;
  const auto j = nlohmann::json::parse(ilt.out);
  EXPECT_EQ(j["method"]["name"], "ilt");
  EXPECT_TRUE(j["hub_fast_vs_ilt"].is_null());
  EXPECT_EQ(runCli("arm " + example("paper-arm.json") + " --method fft").status, 2);
}

// The jerk-limited tip target: `tip_motion.j_max` (rest_to_rest only), strict, absent = as before.
TEST(CliArm, JerkLimitedTipTarget) {
  const flexteach::test::TempDir tmp;
  const auto file = tmp / "scurve.json";
  {
    std::ofstream out(file);
    out << R"({"format":"flexteach-project","version":1,"kind":"arm","arm":{"M_p":0.1},
      "tip_motion":{"profile":"rest_to_rest","distance":1.0,"v_max":2.0,"a_max":4.0,
                    "j_max":40.0,"delay":0.5,"settle_time":1.0},
      "ilt":{"tolerance":1e-7}})";
  }
  CliResult r = runCli("arm " + file.string());
  ASSERT_EQ(r.status, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["warnings"].size(), 0u) << j["warnings"].dump();
  EXPECT_EQ(j["method"]["name"], "residue_series");
  EXPECT_NEAR(j["tip"]["end"].get<double>(), 0.5 + 2 * (0.1 + std::sqrt(0.01 + 1.0)) / 2, 1e-12);
  EXPECT_LT(j["hub_fast_vs_ilt"].get<double>(), 1e-6);
  EXPECT_LT(j["forward_check_max_error"].get<double>(), 1e-4);
}

TEST(CliArm, UnloadedExampleHasTheCantileverFrequencies) {
  CliResult r = runCli("arm " + example("paper-arm.json"));
  ASSERT_EQ(r.status, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  // f₁ = β₁²/(2π τ), τ² = ρ·12·l⁴/(E h²) for the paper's arm.
  const double tau = std::sqrt(2700.0 * 12.0 / (70e9 * 0.002 * 0.002));
  EXPECT_NEAR(j["natural_frequencies_hz"][0].get<double>(),
              1.87510406871196 * 1.87510406871196 / (2 * M_PI * tau), 1e-9);
  EXPECT_NEAR(j["pre_actuation_s"].get<double>(), 0.1, 0.02);
  EXPECT_FALSE(j["swing_back"].get<bool>());
}

TEST(CliIlt, InvertsKnownPairsWithBothMethods) {
  CliResult r = runCli("ilt --num 1 --den \"1 1\" --t 0.5,1,2");
  ASSERT_EQ(r.status, 0) << r.err;
  auto j = nlohmann::json::parse(r.out);
  ASSERT_EQ(j["f"].size(), 3u);
  for (std::size_t i = 0; i < 3; ++i) {
    const double t = j["t"][i].get<double>();
    EXPECT_NEAR(j["f"][i].get<double>(), std::exp(-t), 1e-10);
    EXPECT_GE(j["error_estimate"][i].get<double>(), 0.0);
  }
  CliResult tb = runCli("ilt --num 3 --den \"1 0 9\" --t 0.25,1 --method talbot");
  ASSERT_EQ(tb.status, 0) << tb.err;
  j = nlohmann::json::parse(tb.out);
  EXPECT_NEAR(j["f"][1].get<double>(), std::sin(3.0), 1e-9);
  // e^(−s)/s² → (t − 1)₊ with a larger k (delays converge algebraically).
  CliResult d = runCli("ilt --num 1 --den \"1 0 0\" --delay 1 --t 0.5,2,3 --k 2000");
  ASSERT_EQ(d.status, 0) << d.err;
  j = nlohmann::json::parse(d.out);
  for (std::size_t i = 0; i < 3; ++i) {
    EXPECT_NEAR(j["f"][i].get<double>(), pos(j["t"][i].get<double>() - 1.0), 1e-5);
  }
}

TEST(CliIlt, BadInputExitsTwoWithAClearMessage) {
  CliResult zero = runCli("ilt --num 1 --den \"0 0\" --t 1");
  EXPECT_EQ(zero.status, 2);
  EXPECT_NE(zero.err.find("den must not be the zero polynomial"), std::string::npos) << zero.err;
  CliResult word = runCli("ilt --num x --den 1,1 --t 1");
  EXPECT_EQ(word.status, 2);
  EXPECT_NE(word.err.find("--num must be a list of finite numbers, got \"x\""), std::string::npos);
  CliResult neg_t = runCli("ilt --num 1 --den 1,1 --t -1");
  EXPECT_EQ(neg_t.status, 2);
  EXPECT_NE(neg_t.err.find("t[0] must be > 0 s, got -1"), std::string::npos) << neg_t.err;
  CliResult method = runCli("ilt --num 1 --den 1,1 --t 1 --method euler");
  EXPECT_EQ(method.status, 2);
  CliResult a = runCli("ilt --num 1 --den 1,1 --t 1 --a 0");
  EXPECT_EQ(a.status, 2);
  EXPECT_NE(a.err.find("ilt.a must be in [1, 40], got 0"), std::string::npos);
  EXPECT_EQ(runCli("ilt --num 1 --t 1").status, 2);
}

TEST(CliArm, BadProjectExitsTwo) {
  const flexteach::test::TempDir tmp;
  const auto bad = tmp / "bad_arm.json";
  std::ofstream(bad) << R"({"format":"flexteach-project","version":1,"kind":"arm",
                           "arm":{"E":-1}})";
  CliResult r = runCli("arm " + bad.string());
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("arm.E must be > 0 Pa, got -1"), std::string::npos) << r.err;
  std::ofstream(bad) << R"({"format":"flexteach-project","version":1,"kind":"arm",
                           "tip_motion":{"distance":"far"}})";
  EXPECT_EQ(runCli("arm " + bad.string()).status, 2);
  EXPECT_EQ(runCli("arm " + example("paper-belt.json")).status, 2);
  std::filesystem::remove(bad);
}

using namespace flexteach;

TEST(ArmPipeline, PaperArmWithoutPayload) {
  io::Project p;
  p.kind = io::ProjectKind::kArm;
  double last = -1.0;
  pipeline::ArmRunOptions o;
  o.progress = [&last](double f, std::string_view) {
    EXPECT_GE(f, last);
    last = f;
  };
  auto run = pipeline::runArm(p, o);
  ASSERT_TRUE(run) << run.error().message;
  EXPECT_EQ(last, 1.0);
  const auto& m = run->metrics;
  EXPECT_LT(m.forward_check_max_error, 1e-5);
  EXPECT_NEAR(m.pre_actuation_s, 0.1, 0.02);  // P2: "0.1 sec before and after"
  EXPECT_NEAR(m.post_actuation_s, 0.1, 0.02);
  EXPECT_FALSE(m.swing_back);
  EXPECT_GT(m.rigid_input_residual_vibration, 100 * m.compensated_residual_vibration);
  EXPECT_NEAR(run->motor[run->motor.size() - 1], 5.0 * run->hub[run->hub.size() - 1], 1e-15);
  EXPECT_NEAR(run->hub[run->hub.size() - 1], 1.0, 1e-5);
  EXPECT_NEAR(
      run->modes[0].omega / (2 * std::numbers::pi),
      1.87510406871196 * 1.87510406871196 / std::sqrt(run->model.tau2()) / (2 * std::numbers::pi),
      1e-9);
  const auto j = pipeline::armReport(*run);
  for (const char* key :
       {"natural_frequencies_hz", "zeros", "hub", "pre_actuation_s", "post_actuation_s",
        "forward_check_max_error", "rigid_input_residual_vibration", "ilt", "warnings"}) {
    EXPECT_TRUE(j.contains(key)) << key;
  }
  for (const char* key : {"a", "k", "m", "removed_poles", "error_estimate"}) {
    EXPECT_TRUE(j["ilt"].contains(key)) << key;
  }
}

TEST(ArmPipeline, PayloadNeedsASwingBack) {
  io::Project p;
  p.kind = io::ProjectKind::kArm;
  p.arm.arm.M_p = 0.1;
  p.arm.tip_motion.settle_time = 1.0;
  p.arm.tip_motion.T = 0.01;
  auto run = pipeline::runArm(p);
  ASSERT_TRUE(run) << run.error().message;
  // First period 1/0.875 Hz > the 1 s motion: the hub velocity reverses (P2 Fig. 8).
  EXPECT_GT(1.0 / (run->modes[0].omega / (2 * std::numbers::pi)), 1.0);
  EXPECT_TRUE(run->metrics.swing_back);
  EXPECT_LT(run->metrics.hub_min_velocity, -0.1);
  EXPECT_LT(run->metrics.forward_check_max_error, 1e-4);
}

TEST(ArmPipeline, DampingWarnsAndBadInputFails) {
  io::Project p;
  p.kind = io::ProjectKind::kArm;
  p.arm.arm.c = 1e-4;
  p.arm.tip_motion.T = 0.02;
  p.arm.ilt.k_max = 256;
  auto run = pipeline::runArm(p);
  ASSERT_TRUE(run) << run.error().message;
  bool ill = false;
  for (const auto& w : run->warnings) ill = ill || w.code == "ill_posed_inverse";
  EXPECT_TRUE(ill);
  io::Project belt;
  EXPECT_EQ(pipeline::runArm(belt).error().code, ErrorCode::kInvalidArgument);
  p.arm.arm.rho = -1;
  EXPECT_EQ(pipeline::runArm(p).error().message, "arm.rho must be > 0 kg/m³, got -1");
  std::atomic<bool> cancel{true};
  pipeline::ArmRunOptions o;
  o.cancel = &cancel;
  io::Project ok;
  ok.kind = io::ProjectKind::kArm;
  EXPECT_EQ(pipeline::runArm(ok, o).error().code, ErrorCode::kCancelled);
}

TEST(ArmProject, RoundTripAndStrictKeys) {
  io::Project p;
  p.kind = io::ProjectKind::kArm;
  p.arm.arm.M_p = 0.1;
  p.arm.tip_motion.distance = 0.5;
  p.arm.tip_motion.profile = arm::TipProfile::kRestToRest;
  p.arm.ilt.adaptive = false;
  const std::string text = io::serializeProject(p);
  auto back = io::parseProject(text);
  ASSERT_TRUE(back) << back.error().message;
  EXPECT_EQ(io::serializeProject(*back), text);
  EXPECT_EQ(back->arm.tip_motion.distance, 0.5);
  auto typo = io::parseProject(R"({"format":"flexteach-project","version":1,"kind":"arm",
                                   "tip_motion":{"durration":1}})");
  ASSERT_FALSE(typo);
  EXPECT_NE(typo.error().message.find("durration"), std::string::npos);
  auto neg = io::parseProject(R"({"format":"flexteach-project","version":1,"kind":"arm",
                                  "arm":{"J_p":-1}})");
  ASSERT_FALSE(neg);
  EXPECT_EQ(neg.error().message, "arm.J_p must be >= 0 kg·m², got -1");
  // tip_motion.j_max: written only when set (the text, hence the hash, of a project without it
  // is unchanged), strict, rest_to_rest only.
  EXPECT_EQ(text.find("j_max"), std::string::npos);
  p.arm.tip_motion.j_max = 40.0;
  const std::string with = io::serializeProject(p);
  auto jb = io::parseProject(with);
  ASSERT_TRUE(jb) << jb.error().message;
  EXPECT_EQ(jb->arm.tip_motion.j_max, 40.0);
  EXPECT_EQ(io::serializeProject(*jb), with);
  const std::string head = R"({"format":"flexteach-project","version":1,"kind":"arm",)";
  auto neg_j = io::parseProject(head + R"("tip_motion":{"profile":"rest_to_rest","j_max":-1}})");
  ASSERT_FALSE(neg_j);
  EXPECT_EQ(neg_j.error().message, "tip_motion.j_max must be > 0 m/s³, got -1");
  auto word = io::parseProject(head + R"("tip_motion":{"profile":"rest_to_rest","j_max":"x"}})");
  ASSERT_FALSE(word);
  EXPECT_NE(word.error().message.find("tip_motion.j_max"), std::string::npos)
      << word.error().message;
  auto bb = io::parseProject(head + R"("tip_motion":{"profile":"bang_bang","j_max":40}})");
  ASSERT_FALSE(bb);
  EXPECT_NE(bb.error().message.find("tip_motion.j_max needs profile \"rest_to_rest\""),
            std::string::npos)
      << bb.error().message;
  for (const auto& e : io::embeddedExamples()) {
    if (e.file_name.starts_with("paper-arm")) {
      EXPECT_TRUE(io::parseProject(e.json)) << e.file_name;
    }
  }
}

}  // namespace
