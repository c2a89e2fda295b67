// One project, one hash (issue 20): the run on screen, Save Run, the export preview and file, and
// the report all carry io::projectHash of the project as run — the hash `flexteach-cli export`
// and `log add` print for the same project file (tests/app/cli_export_test.cpp).

#include <gtest/gtest.h>

#include <QSignalSpy>
#include <QTemporaryDir>
#include <fstream>
#include <nlohmann/json.hpp>

#include "flexteach/io/project.hpp"
#include "flexteach/storage/experiment_log.hpp"
#include "flexteach/ui/presenters/experiments_overlay.hpp"
#include "flexteach/ui/presenters/experiments_presenter.hpp"
#include "flexteach/ui/presenters/export_presenter.hpp"
#include "flexteach/ui/presenters/run_presenter.hpp"
#include "flexteach/ui/report/report_writer.hpp"
#include "ui_test_support.hpp"

namespace flexteach::ui {
namespace {

using test::waitFor;

// Every example the GUI opens (belt and arm; the notes and an excitation section included, which
// a project rebuilt from the run alone would lose).
TEST(ProjectHash, RunSaveExportAndReportCarryTheHashOfTheProjectAsRun) {
  for (const io::ExampleProject& e : io::embeddedExamples()) {
    auto project = io::parseProject(e.json);
    ASSERT_TRUE(project) << e.file_name;
    if (project->kind == io::ProjectKind::kMulti) continue;  // no single-axis save or report
    SCOPED_TRACE(e.file_name);
    const std::string want = io::projectHash(*project);

    RunPresenter runner(pipelineRunFunction());
    runner.runNow(*project);
    ASSERT_TRUE(waitFor([&] { return !runner.isBusy(); }, 60000));
    const RunOutcome outcome = runner.lastResult();
    ASSERT_FALSE(outcome.error) << outcome.error->message;
    ASSERT_TRUE(outcome.project);
    EXPECT_EQ(io::projectHash(*outcome.project), want);

    // Save Run: the record the log stores, and the hash the log computes from its JSON.
    auto record = runRecord(outcome);
    ASSERT_TRUE(record) << record.error().message;
    QTemporaryDir dir;
    auto log = storage::ExperimentLog::open(dir.filePath(QStringLiteral("e.sqlite")).toStdString());
    ASSERT_TRUE(log) << log.error().message;
    auto id = log->addRun(*record);
    ASSERT_TRUE(id) << id.error().message;
    auto stored = log->loadRun(*id);
    ASSERT_TRUE(stored) << stored.error().message;
    EXPECT_EQ(stored->project_hash, want);

    // The exported file.
    ExportPresenter exporter(outcome);
    io::exporting::ExportParams params = exporter.params();
    params.format = io::exporting::Format::kJson;
    params.unit = io::exporting::Unit::kRad;
    exporter.setParams(params);
    const QString file = dir.filePath(QStringLiteral("u.json"));
    auto summary = exporter.exportTo(file);
    ASSERT_TRUE(summary) << summary.error().message;
    std::ifstream in(file.toStdString());
    const auto j = nlohmann::json::parse(in, nullptr, false);
    ASSERT_FALSE(j.is_discarded());
    EXPECT_EQ(j.at("metadata").at("project_hash").get<std::string>(), want);

    // The report's title block.
    ReportInput input;
    input.project = *project;
    input.run = outcome;
    const ReportContent content = reportContent(input);
    bool found = false;
    for (const auto& [label, value] : content.info) {
      if (label == QStringLiteral("Project hash")) {
        found = true;
        EXPECT_EQ(value.toStdString(), want);
      }
    }
    EXPECT_TRUE(found);
  }
}

}  // namespace
}  // namespace flexteach::ui
