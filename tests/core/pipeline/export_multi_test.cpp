#include "flexteach/pipeline/export_multi.hpp"

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <sstream>

#include "flexteach/pipeline/export_run.hpp"
#include "support/temp_dir.hpp"

namespace flexteach::pipeline {
namespace {

namespace ex = io::exporting;

io::Project twoAxisExport() {
  for (const auto& e : io::embeddedExamples()) {
    if (e.file_name == "two-axis.json") return *io::parseProject(e.json);
  }
  ADD_FAILURE() << "two-axis.json is not embedded";
  return io::Project{};
}

MultiRun quickRun(const io::Project& p) {
  MultiRunOptions o;
  o.inertia_study = false;
  auto r = runMulti(p, o);
  EXPECT_TRUE(r) << (r ? "" : r.error().message);
  return r ? *r : MultiRun{};
}

// Rows of a CSV file without its '#' lines; the first row is the header.
std::vector<std::vector<std::string>> csvRows(const std::string& text) {
  std::vector<std::vector<std::string>> rows;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) {
    if (line.empty() || line[0] == '#') continue;
    std::vector<std::string> cells;
    std::istringstream l(line);
    for (std::string c; std::getline(l, c, ',');) cells.push_back(c);
    rows.push_back(std::move(cells));
  }
  return rows;
}

TEST(ExportMulti, TheCsvColumnsShareTheTimeAndEachIsItsAxisOwnTaughtData) {
  const io::Project p = twoAxisExport();
  const MultiRun run = quickRun(p);
  ASSERT_EQ(run.axes.size(), 2u);
  flexteach::test::TempDir dir;
  ex::ExportParams params;
  params.format = ex::Format::kCsv;
  auto r = exportMulti(p, run, params, dir / "robot.csv");
  ASSERT_TRUE(r) << r.error().message;
  ASSERT_EQ(r->files.size(), 1u);
  const auto rows = csvRows(flexteach::test::slurp(dir / "robot.csv"));
  ASSERT_GT(rows.size(), 2u);
  EXPECT_EQ(rows[0], (std::vector<std::string>{"t_s", "base_rad", "wrist_rad"}));
  const Eigen::VectorXd& u0 = run.axes[0].belt->compensated.u;
  const Eigen::VectorXd& u1 = run.axes[1].belt->compensated.u;
  const auto n = static_cast<std::size_t>(std::max(u0.size(), u1.size()));
  ASSERT_EQ(rows.size(), n + 1);
  const double T = run.axes[0].project.belt.motion.T;
  for (std::size_t k = 0; k < n; ++k) {
    const auto& row = rows[k + 1];
    ASSERT_EQ(row.size(), 3u);
    const auto i = static_cast<Eigen::Index>(k);
    EXPECT_EQ(std::stod(row[0]), static_cast<double>(k) * T);
    // %.17g reads back exactly; an axis that ended holds its last value.
    EXPECT_EQ(std::stod(row[1]), u0[std::min<Eigen::Index>(i, u0.size() - 1)]) << k;
    EXPECT_EQ(std::stod(row[2]), u1[std::min<Eigen::Index>(i, u1.size() - 1)]) << k;
  }
  auto table = multiTable(run, ex::SignalKind::kObjective);
  ASSERT_TRUE(table);
  EXPECT_EQ(table->columns[1].head(run.axes[1].belt->objective.pos.size()),
            run.axes[1].belt->objective.pos);
}

TEST(ExportMulti, JsonHoldsTheSameColumns) {
  const io::Project p = twoAxisExport();
  const MultiRun run = quickRun(p);
  flexteach::test::TempDir dir;
  ex::ExportParams params;
  params.format = ex::Format::kJson;
  params.unit = ex::Unit::kDeg;
  ASSERT_TRUE(exportMulti(p, run, params, dir / "robot.json"));
  const auto j = nlohmann::json::parse(flexteach::test::slurp(dir / "robot.json"));
  EXPECT_EQ(j["format"], "flexteach-multi-export");
  ASSERT_EQ(j["axes"].size(), 2u);
  EXPECT_EQ(j["axes"][1]["name"], "wrist");
  const Eigen::VectorXd& u1 = run.axes[1].belt->compensated.u;
  ASSERT_EQ(j["axes"][1]["values"].size(), j["t"].size());
  EXPECT_DOUBLE_EQ(j["axes"][1]["values"][100].get<double>(), u1[100] * 180.0 / M_PI);
}

TEST(ExportMulti, Cia402WritesOneFilePerAxisEqualToTheSingleAxisExport) {
  const io::Project p = twoAxisExport();
  const MultiRun run = quickRun(p);
  flexteach::test::TempDir dir;
  ex::ExportParams params;
  params.format = ex::Format::kCia402;
  params.unit = ex::Unit::kCounts;
  params.counts_per_rev = 131072;
  params.cia402.exponent = -5;  // 250 µs = 25 × 10⁻⁵ s (the default −3 encodes whole ms only)
  auto r = exportMulti(p, run, params, dir / "robot.csv");
  ASSERT_TRUE(r) << r.error().message;
  ASSERT_EQ(r->files.size(), 2u);
  for (const AxisRun& a : run.axes) {
    SCOPED_TRACE(a.name);
    const auto file = dir / ("robot-" + a.name + ".csv");
    ASSERT_TRUE(std::filesystem::exists(file));
    auto data = beltExportData(a.project, *a.belt, ex::SignalKind::kTaught);
    ASSERT_TRUE(data);
    auto expected = ex::makeExporter(ex::Format::kCia402)->render(*data, params);
    ASSERT_TRUE(expected);
    // Identical but for the creation time stamp.
    auto strip = [](const std::string& s) {
      std::string out;
      std::istringstream in(s);
      for (std::string line; std::getline(in, line);) {
        if (line.find("created") == std::string::npos) out += line + "\n";
      }
      return out;
    };
    EXPECT_EQ(strip(flexteach::test::slurp(file)), strip(expected->text));
  }
  EXPECT_EQ(axisExportPath("/x/robot.csv", "a b/c", ".csv"), "/x/robot-a_b_c.csv");
}

TEST(ExportMulti, DifferentPeriodsAreAClearErrorForTheCombinedTable) {
  io::Project p = twoAxisExport();
  p.multi.axes[1].belt.motion.T = 0.0005;
  const MultiRun run = quickRun(p);
  flexteach::test::TempDir dir;
  ex::ExportParams params;
  auto r = exportMulti(p, run, params, dir / "robot.csv");
  ASSERT_FALSE(r);
  EXPECT_EQ(r.error().code, ErrorCode::kInvalidArgument);
  EXPECT_NE(r.error().message.find("axis wrist has T = 0.0005 s"), std::string::npos)
      << r.error().message;
  EXPECT_FALSE(std::filesystem::exists(dir / "robot.csv"));
  params.cycle = 0.001;
  p.multi.axes[1].belt.motion.T = 0.00025;
  auto again = exportMulti(p, quickRun(p), params, dir / "robot.csv");
  ASSERT_FALSE(again);
  EXPECT_EQ(again.error().code, ErrorCode::kUnsupported);
}

}  // namespace
}  // namespace flexteach::pipeline
