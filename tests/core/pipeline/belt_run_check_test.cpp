// A belt run whose two simulations disagree, or whose figures are not finite, fails naming the
// likely field instead of reporting rounding as a result (issue 18: the absurd-physics cases).
#include "flexteach/pipeline/belt_run_check.hpp"

#include <gtest/gtest.h>

#include <functional>
#include <string>

#include "flexteach/pipeline/run_belt.hpp"

namespace flexteach::pipeline {
namespace {

struct AbsurdCase {
  const char* what;
  std::function<void(io::BeltProject&)> edit;
  const char* field;  // the JSON path the message must name
};

TEST(BeltRunCheck, AbsurdButFiniteInputsFailNamingTheLikelyField) {
  const AbsurdCase cases[] = {
      {"a_max 1e308", [](io::BeltProject& p) { p.motion.a_max = 1e308; }, "motion.a_max"},
      {"Kv 1e-300", [](io::BeltProject& p) { p.drive.Kv = 1e-300; }, "drive.Kv"},
      {"K_L 1e15", [](io::BeltProject& p) { p.drive.K_L = 1e15; }, "drive.K_L"},
      {"γ 1e6 with zoh",
       [](io::BeltProject& p) {
         p.compensation.gamma = 1e6;
         p.compensation.method = compensation::Method::kZoh;
       },
       "compensation.gamma"},
  };
  for (const auto& c : cases) {
    SCOPED_TRACE(c.what);
    io::Project project = io::defaultProject();
    c.edit(project.belt);
    auto run = runBelt(project);
    ASSERT_FALSE(run) << "reported as a result";
    EXPECT_EQ(run.error().code, ErrorCode::kNotConverged);
    EXPECT_NE(run.error().message.find(c.field), std::string::npos) << run.error().message;
  }
}

// The stated accuracy: on every shipped belt example the two simulations agree to 1e-11 rad,
// five orders inside the check's bound, so the check never refuses a sound run.
TEST(BeltRunCheck, TheShippedExamplesAgreeFarInsideTheBound) {
  int checked = 0;
  for (const auto& e : io::embeddedExamples()) {
    auto project = io::parseProject(e.json);
    ASSERT_TRUE(project) << e.file_name;
    if (project->kind != io::ProjectKind::kBelt) continue;
    auto run = runBelt(*project);
    ASSERT_TRUE(run) << e.file_name << ": " << run.error().message;
    EXPECT_LT(run->metrics.numerical_vs_analytical_position, 1e-11) << e.file_name;
    EXPECT_LT(run->metrics.numerical_vs_analytical_velocity, 1e-10) << e.file_name;
    EXPECT_TRUE(likelyCauseOfBadRun(*run).empty()) << e.file_name;
    ++checked;
  }
  EXPECT_GE(checked, 3);
}

}  // namespace
}  // namespace flexteach::pipeline
