// multiRunRecord: a multi-axis run stored as one experiment-log run, each axis' series grouped
// under "axes/<name>/", bit for bit the axis' own run, on the common time line; and the log
// stores and reads it back.

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <set>

#include "flexteach/pipeline/run_records.hpp"
#include "flexteach/storage/experiment_log.hpp"
#include "support/temp_dir.hpp"

namespace flexteach::pipeline {
namespace {

io::Project twoAxisProject() {
  for (const auto& e : io::embeddedExamples()) {
    if (e.file_name == "two-axis.json") return *io::parseProject(e.json);
  }
  ADD_FAILURE() << "two-axis.json is not embedded";
  return io::Project{};
}

TEST(MultiRunRecord, OneRunWithEveryAxisSeriesGroupedAndStored) {
  const io::Project project = twoAxisProject();
  MultiRunOptions o;
  o.inertia_study = false;
  o.safe_gamma = false;
  auto run = runMulti(project, o);
  ASSERT_TRUE(run) << run.error().message;
  ASSERT_GE(run->axes.size(), 2u);
  const storage::RunRecord r = multiRunRecord(project, *run);
  EXPECT_EQ(r.kind, "multi");
  EXPECT_EQ(r.project_json, io::serializeProject(project));
  ASSERT_TRUE(r.parameters.contains("axes"));
  EXPECT_EQ(r.parameters["axes"].size(), run->axes.size());
  EXPECT_EQ(r.parameters["move_time"].get<double>(), run->move_time);
  EXPECT_TRUE(r.validate());

  std::set<std::string> names;
  for (const auto& s : r.series) EXPECT_TRUE(names.insert(s.name).second) << s.name;
  for (const AxisRun& a : run->axes) {
    const std::string prefix = "axes/" + a.name + "/";
    EXPECT_EQ(r.parameters["axes"][&a - run->axes.data()]["name"], a.name);
    if (a.belt) {
      const storage::Series* u = storage::findSeries(r.series, prefix + "comp_u");
      ASSERT_NE(u, nullptr) << prefix;
      ASSERT_EQ(u->values.size(), static_cast<std::size_t>(a.belt->compensated.u.size()));
      for (std::size_t k = 0; k < u->values.size(); ++k) {
        ASSERT_EQ(u->values[k], a.belt->compensated.u[static_cast<Eigen::Index>(k)]) << k;
      }
      EXPECT_EQ(u->dt, a.project.belt.motion.T);
      EXPECT_EQ(u->t0, a.time_offset);
    }
    if (a.arm) {
      const storage::Series* hub = storage::findSeries(r.series, prefix + "hub");
      ASSERT_NE(hub, nullptr) << prefix;
      EXPECT_EQ(hub->values.size(), static_cast<std::size_t>(a.arm->hub.size()));
      EXPECT_EQ(hub->t0, a.time_offset);
    }
  }

  test::TempDir dir;
  auto log = storage::ExperimentLog::open(dir.path() / "log.sqlite");
  ASSERT_TRUE(log) << log.error().message;
  auto id = log->addRun(r);
  ASSERT_TRUE(id) << id.error().message;
  auto back = log->loadRun(*id, /*with_series=*/true);
  ASSERT_TRUE(back) << back.error().message;
  EXPECT_EQ(back->kind, "multi");
  EXPECT_EQ(back->series.size(), r.series.size());
  EXPECT_FALSE(back->project_hash.empty());
}

}  // namespace
}  // namespace flexteach::pipeline
