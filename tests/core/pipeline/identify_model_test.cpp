// pipeline::identifyModel: the log's columns mapped with units as `log import` does, the input
// from a log column or the project's taught data, a measurement record of the experiment log,
// and the identified project. Logs are written from the simulator with a known drive model.
#include "flexteach/pipeline/identify_model.hpp"

#include <gtest/gtest.h>

#include <cstdio>
#include <numbers>
#include <string>

#include "flexteach/belt/belt_model.hpp"
#include "flexteach/simulation/belt_simulation.hpp"
#include "flexteach/trajectory/planner.hpp"

namespace flexteach::pipeline {
namespace {

io::Project startProject() {
  io::Project p = io::defaultProject();
  p.belt.compensation.method = compensation::Method::kNone;  // taught data = the trapezoid
  return p;
}

belt::BeltParams truth() {
  belt::BeltParams b = startProject().belt.drive;
  b.J_M *= 1.3;
  b.J_L *= 0.8;
  b.K_L *= 1.3;
  b.D_L *= 0.8;
  return b;
}

struct Sim {
  Eigen::VectorXd u, motor, load;
  double T;
};

Sim simulate() {
  const auto r = trajectory::planTrajectory(startProject().belt.motion);
  auto s = simulation::simulateNumeric(*belt::makeBeltModel(truth()), r->pos, r->T);
  return {r->pos, s->motor_pos, s->load_pos, r->T};
}

// "t [s],u [mrad],pos motor [rev],load [deg]" (time, input, motor, load in four units).
std::string csv(const Sim& s) {
  std::string out = "t [s],u [mrad],pos motor [rev],load [deg]\n";
  char line[200];
  for (Eigen::Index i = 0; i < s.u.size(); ++i) {
    std::snprintf(line, sizeof line, "%.17g,%.17g,%.17g,%.17g\n", static_cast<double>(i) * s.T,
                  s.u[i] * 1e3, s.motor[i] / (2 * std::numbers::pi),
                  s.load[i] * 180 / std::numbers::pi);
    out += line;
  }
  return out;
}

TEST(IdentifyModel, GuessesColumnsConvertsUnitsAndUsesTheLoggedInput) {
  const Sim s = simulate();
  auto table = io::parseLog(csv(s));
  ASSERT_TRUE(table.has_value()) << table.error().message;
  const IdentifyColumns c = guessIdentifyColumns(*table);
  EXPECT_EQ(c.channels.time.column, "#1");
  ASSERT_TRUE(c.input && c.channels.motor && c.channels.load);
  EXPECT_EQ(c.input->column, "#2");
  EXPECT_EQ(c.channels.motor->column, "#3");
  EXPECT_EQ(c.channels.load->column, "#4");
  auto r = identifyModel(startProject(), *table, c, "log.csv");
  ASSERT_TRUE(r.has_value()) << r.error().message;
  EXPECT_FALSE(r->input_from_project);
  EXPECT_NEAR(r->fit.params.K_L, truth().K_L, 1e-6 * truth().K_L);
  EXPECT_NEAR(r->fit.params.J_M, truth().J_M, 1e-6 * truth().J_M);
  EXPECT_EQ(r->identified.name, startProject().name + " (identified)");
  EXPECT_NE(r->identified.notes.find("log.csv"), std::string::npos);
  EXPECT_EQ(r->identified.belt.drive.K_L, r->fit.params.K_L);
  EXPECT_EQ(r->identified.belt.motion.distance, startProject().belt.motion.distance);
  const auto j = toJson(*r);
  EXPECT_EQ(j["input"], "log");
  EXPECT_EQ(j["parameters"].size(), 4u);
  EXPECT_EQ(j["parameters"][2]["name"], "K_L");
  EXPECT_EQ(j["parameters"][2]["unit"], "N·m/rad");
}

TEST(IdentifyModel, MapWithoutInputUsesTheProjectsTaughtData) {
  const Sim s = simulate();
  auto table = io::parseLog(csv(s));
  ASSERT_TRUE(table.has_value());
  auto c = parseIdentifyColumns(*table, "time=t,motor=pos motor,load=#4");
  ASSERT_TRUE(c.has_value()) << c.error().message;
  EXPECT_FALSE(c->input.has_value());  // not mapped: the project's taught data
  auto r = identifyModel(startProject(), *table, *c, "log.csv");
  ASSERT_TRUE(r.has_value()) << r.error().message;
  EXPECT_TRUE(r->input_from_project);
  ASSERT_EQ(r->fit.channels.size(), 2u);
  EXPECT_EQ(r->fit.channels[1].channel, "load");
  EXPECT_NEAR(r->fit.params.K_L, truth().K_L, 1e-6 * truth().K_L);
  EXPECT_FALSE(parseIdentifyColumns(*table, "speed=t").has_value());
  EXPECT_FALSE(parseIdentifyColumns(*table, "time=nope").has_value());
}

TEST(IdentifyModel, FromAMeasurementRecord) {
  const Sim s = simulate();
  storage::MeasurementRecord m;
  m.source_name = "scope.csv";
  std::vector<double> t(static_cast<std::size_t>(s.u.size()));
  for (std::size_t i = 0; i < t.size(); ++i) t[i] = 3.0 + static_cast<double>(i) * s.T;
  m.series.push_back({"t", "s", s.T, 3.0, t});
  m.series.push_back({"motor_pos", "rad", s.T, 3.0, {s.motor.begin(), s.motor.end()}});
  m.series.push_back({"load_pos", "rad", s.T, 3.0, {s.load.begin(), s.load.end()}});
  auto r = identifyModel(startProject(), m);
  ASSERT_TRUE(r.has_value()) << r.error().message;
  EXPECT_TRUE(r->input_from_project);
  EXPECT_EQ(r->source, "scope.csv");
  EXPECT_NEAR(r->fit.params.J_M, truth().J_M, 1e-6 * truth().J_M);
  EXPECT_NEAR(r->fit.offset_s, 0.0, 1e-6 * s.T);  // the log's clock starts at 3 s: relative
  // With its run: the run's stored project is the start.
  storage::RunRecord run;
  run.id = 7;
  run.kind = "belt";
  run.project_json = io::serializeProject(startProject());
  m.run_id = 7;
  auto with_run = identifyModel(run, m);
  ASSERT_TRUE(with_run.has_value()) << with_run.error().message;
  EXPECT_EQ(with_run->fit.params.K_L, r->fit.params.K_L);
  m.run_id = 8;
  auto other = identifyModel(run, m);
  ASSERT_FALSE(other.has_value());
  EXPECT_NE(other.error().message.find("belongs to run 8"), std::string::npos);
  io::Project arm = io::defaultProject();
  arm.kind = io::ProjectKind::kArm;
  auto bad = identifyModel(arm, m);
  ASSERT_FALSE(bad.has_value());
  EXPECT_NE(bad.error().message.find("belt project"), std::string::npos);
}

}  // namespace
}  // namespace flexteach::pipeline
