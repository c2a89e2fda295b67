// The commissioning report (PDF): written in process and by `flexteach --report`, read back with
// poppler (pdfinfo, pdftotext, pdftoppm).
#include <gtest/gtest.h>

#include <QAction>
#include <QImage>
#include <QProcess>
#include <QRegularExpression>
#include <QSet>
#include <fstream>

#include "flexteach/ui/app/export_controller.hpp"
#include "flexteach/ui/app/report_controller.hpp"
#include "flexteach/ui/main_window.hpp"
#include "flexteach/ui/params/param_table.hpp"
#include "flexteach/ui/presenters/arm_view_model.hpp"
#include "flexteach/ui/presenters/run_presenter.hpp"
#include "flexteach/ui/report/report_writer.hpp"
#include "support/temp_dir.hpp"
#include "ui_test_support.hpp"

namespace flexteach::ui {
namespace {

struct Tool {
  int exit_code = -1;
  QString out;
  QString err;
};

Tool runTool(const QString& program, const QStringList& args, int timeout_ms = 60000) {
  QProcess p;
  p.start(program, args);
  Tool t;
  if (!p.waitForFinished(timeout_ms) || p.exitStatus() != QProcess::NormalExit) return t;
  t.exit_code = p.exitCode();
  t.out = QString::fromUtf8(p.readAllStandardOutput());
  t.err = QString::fromUtf8(p.readAllStandardError());
  return t;
}

QString qpath(const std::filesystem::path& p) { return QString::fromStdString(p.string()); }

int pdfPages(const QString& pdf) {
  const Tool info = runTool(QStringLiteral("pdfinfo"), {pdf});
  const auto m = QRegularExpression(QStringLiteral("Pages:\\s+(\\d+)")).match(info.out);
  return m.hasMatch() ? m.captured(1).toInt() : -1;
}

// The PDF's text with every run of white space as one blank (table cells, wrapped lines).
QString pdfText(const QString& pdf) {
  const Tool text = runTool(QStringLiteral("pdftotext"), {pdf, QStringLiteral("-")});
  return text.out.simplified();
}

// Number of distinct colours of page `page` rendered at 40 dpi (0: not rendered).
int renderedColours(const QString& pdf, int page, const std::filesystem::path& dir) {
  const QString prefix = qpath(dir / ("page" + std::to_string(page)));
  const Tool ppm = runTool(QStringLiteral("pdftoppm"),
                           {QStringLiteral("-r"), QStringLiteral("40"), QStringLiteral("-png"),
                            QStringLiteral("-f"), QString::number(page), QStringLiteral("-l"),
                            QString::number(page), QStringLiteral("-singlefile"), pdf, prefix});
  const QImage image(prefix + QStringLiteral(".png"));
  if (ppm.exit_code != 0 || image.isNull()) return 0;
  QSet<QRgb> colours;
  int dark = 0;
  for (int y = 0; y < image.height(); ++y) {
    for (int x = 0; x < image.width(); ++x) {
      const QRgb c = image.pixel(x, y);
      colours.insert(c);
      if (qGray(c) < 160) ++dark;
    }
  }
  return dark > 200 ? int(colours.size()) : 0;  // ink on the page, not just a white sheet
}

struct ExampleRun {
  QString file;
  io::Project project;
  RunOutcome run;
};

std::vector<ExampleRun> exampleRuns() {
  std::vector<ExampleRun> runs;
  const RunFunction run = pipelineRunFunction();
  for (const io::ExampleProject& e : io::embeddedExamples()) {
    auto project = io::parseProject(e.json);
    EXPECT_TRUE(project) << e.file_name;
    if (!project) continue;
    if (project->kind == io::ProjectKind::kMulti) continue;  // reports are single-axis
    RunControl control;
    ExampleRun r{QString::fromUtf8(e.file_name.data(), qsizetype(e.file_name.size())), *project,
                 run(*project, control)};
    runs.push_back(std::move(r));
  }
  return runs;
}

// Pages: title, parameters and metrics, then a page per group of plot panels.
int minimumPages(const ReportContent& c) {
  return 1 + int(reportPlotPages(c.plots.panels.size()).size()) + int(c.bode.size());
}

TEST(Report, EveryExampleInProcessHasItsValuesMetricsAndPages) {
  flexteach::test::TempDir dir;
  const auto runs = exampleRuns();
  ASSERT_GE(runs.size(), 3u);
  for (const ExampleRun& r : runs) {
    SCOPED_TRACE(r.file.toStdString());
    ASSERT_TRUE(r.run.belt || r.run.arm) << (r.run.error ? r.run.error->message : "");
    ReportInput input;
    input.project = r.project;
    input.run = r.run;
    const ReportContent content = reportContent(input);
    ASSERT_FALSE(content.plots.panels.empty());
    const QString pdf = qpath(dir / (r.file.toStdString() + ".pdf"));
    const auto pages = writeReport(content, pdf);
    ASSERT_TRUE(pages) << pages.error().message;
    EXPECT_GE(*pages, minimumPages(content));
    EXPECT_LE(*pages, minimumPages(content) + 2);
    EXPECT_EQ(pdfPages(pdf), *pages);

    const QString text = pdfText(pdf);
    EXPECT_TRUE(text.contains(QString::fromStdString(r.project.name)));
    EXPECT_TRUE(text.contains(QString::fromStdString(io::projectHash(r.project))));
    EXPECT_TRUE(text.contains(QStringLiteral("Page %1 of %1").arg(*pages)));
    // Every parameter value as the parameter panel shows it, with its JSON key.
    for (const ParamMeta& meta : paramTable(r.project.kind)) {
      const QString value = reportParamValue(meta, r.project);
      EXPECT_TRUE(text.contains(value.simplified())) << meta.key << " = " << value.toStdString();
      EXPECT_TRUE(text.contains(QString::fromStdString(meta.key))) << meta.key;
    }
    // Every metric value exactly as the metrics report formats it.
    const MetricsReport metrics =
        r.run.belt ? beltMetricsReport(*r.run.belt) : armMetricsReport(*r.run.arm);
    ASSERT_FALSE(metrics.rows.empty());
    for (const MetricRow& row : metrics.rows) {
      if (row.value.isEmpty() || row.name == QStringLiteral("Run time")) continue;
      EXPECT_TRUE(text.contains(row.value.simplified()))
          << row.section.toStdString() << " / " << row.name.toStdString() << " = "
          << row.value.toStdString();
    }
    // The title page and a plot page are drawn, not blank.
    EXPECT_GT(renderedColours(pdf, 1, dir.path()), 8);
    EXPECT_GT(renderedColours(pdf, *pages, dir.path()), 8);
  }
}

TEST(Report, ComparisonExportsAndNotesAreIncluded) {
  flexteach::test::TempDir dir;
  ReportInput input;
  input.project = io::defaultProject();
  input.project.notes = "Commissioned on line 3, belt retensioned";
  RunControl control;
  input.run = pipelineRunFunction()(input.project, control);
  input.comparison = QStringLiteral("load_pos: offset 0.5 ms, RMS aligned 1.0001e-06 rad");
  input.exports = {QStringLiteral("csv (signal u): belt_u.csv — 2270 samples, final count 131006")};
  const QString pdf = qpath(dir / "report.pdf");
  ASSERT_TRUE(writeReport(reportContent(input), pdf));
  const QString text = pdfText(pdf);
  EXPECT_TRUE(text.contains(QStringLiteral("Commissioned on line 3, belt retensioned")));
  EXPECT_TRUE(text.contains(QStringLiteral("RMS aligned 1.0001e-06 rad")));
  EXPECT_TRUE(text.contains(QStringLiteral("final count 131006")));
  EXPECT_TRUE(text.contains(QStringLiteral("Measured vs simulated")));
}

TEST(Report, WithoutARunTheReportSaysWhy) {
  flexteach::test::TempDir dir;
  ReportInput input;
  input.project = io::defaultProject();
  input.run.error = Error{ErrorCode::kInfeasible, "motion.v_max cannot be reached"};
  const QString pdf = qpath(dir / "failed.pdf");
  const auto pages = writeReport(reportContent(input), pdf);
  ASSERT_TRUE(pages);
  EXPECT_EQ(*pages, 1);
  EXPECT_TRUE(pdfText(pdf).contains(QStringLiteral("motion.v_max cannot be reached")));
}

TEST(Report, PlotPanelsAreGroupedThreeAPageAndNeverOneAlone) {
  using Pages = std::vector<std::pair<std::size_t, std::size_t>>;
  EXPECT_EQ(reportPlotPages(0), Pages{});
  EXPECT_EQ(reportPlotPages(1), (Pages{{0, 1}}));
  EXPECT_EQ(reportPlotPages(3), (Pages{{0, 3}}));
  EXPECT_EQ(reportPlotPages(4), (Pages{{0, 4}}));
  EXPECT_EQ(reportPlotPages(6), (Pages{{0, 3}, {3, 6}}));
  EXPECT_EQ(reportPlotPages(7), (Pages{{0, 3}, {3, 7}}));
  EXPECT_EQ(reportPlotPages(8), (Pages{{0, 3}, {3, 6}, {6, 8}}));
}

TEST(Report, AMissingFolderIsAnIoError) {
  flexteach::test::TempDir dir;
  const auto pages = writeReport(ReportContent{}, qpath(dir / "no" / "such" / "r.pdf"));
  ASSERT_FALSE(pages);
  EXPECT_EQ(pages.error().code, ErrorCode::kIo);
}

QProcessEnvironment offscreen() {
  QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
  env.insert(QStringLiteral("QT_QPA_PLATFORM"), QStringLiteral("offscreen"));
  return env;
}

TEST(Report, TheExecutableWritesTheReportOfEveryExample) {
  flexteach::test::TempDir dir;
  for (const ExampleRun& r : exampleRuns()) {
    SCOPED_TRACE(r.file.toStdString());
    const auto json = dir / r.file.toStdString();
    for (const io::ExampleProject& e : io::embeddedExamples()) {
      if (e.file_name == r.file.toStdString()) std::ofstream(json) << e.json;
    }
    const QString pdf = qpath(dir / (r.file.toStdString() + ".pdf"));
    QProcess gui;
    gui.setProcessEnvironment(offscreen());
    gui.start(QStringLiteral(FLEXTEACH_GUI), {qpath(json), QStringLiteral("--report"), pdf,
                                              QStringLiteral("--db"), qpath(dir / "log.sqlite")});
    ASSERT_TRUE(gui.waitForFinished(120000));
    EXPECT_EQ(gui.exitStatus(), QProcess::NormalExit);
    EXPECT_EQ(gui.exitCode(), 0) << gui.readAllStandardError().toStdString();
    ReportInput input;
    input.project = r.project;
    input.run = r.run;
    if (auto page = modelBodePage(r.project)) input.bode.push_back(std::move(*page));  // as the GUI
    const ReportContent content = reportContent(input);
    const int pages = pdfPages(pdf);
    EXPECT_GE(pages, minimumPages(content));
    const auto expected = writeReport(content, qpath(dir / "in_process.pdf"));
    ASSERT_TRUE(expected);
    EXPECT_EQ(pages, *expected);
    const QString text = pdfText(pdf);
    EXPECT_TRUE(text.contains(QString::fromStdString(r.project.name)));
    EXPECT_GT(renderedColours(pdf, 1, dir.path()), 8);
  }
}

TEST(Report, TheExecutableExitsWithOneWhenItCannotWriteAndTwoForABadProject) {
  flexteach::test::TempDir dir;
  QProcess gui;
  gui.setProcessEnvironment(offscreen());
  gui.start(QStringLiteral(FLEXTEACH_GUI),
            {QStringLiteral("--report"), qpath(dir / "missing" / "r.pdf"), QStringLiteral("--db"),
             qpath(dir / "log.sqlite")});
  ASSERT_TRUE(gui.waitForFinished(120000));
  EXPECT_EQ(gui.exitCode(), 1);
  EXPECT_TRUE(gui.readAllStandardError().contains("r.pdf"));

  QProcess bad;
  bad.setProcessEnvironment(offscreen());
  bad.start(QStringLiteral(FLEXTEACH_GUI),
            {qpath(dir / "missing.json"), QStringLiteral("--report"), qpath(dir / "r.pdf")});
  ASSERT_TRUE(bad.waitForFinished(60000));
  EXPECT_EQ(bad.exitCode(), 2);
  EXPECT_FALSE(std::filesystem::exists(dir / "r.pdf"));
}

TEST(Report, TheMainWindowHasTheMenuEntryAndWritesTheRunOnScreen) {
  flexteach::test::TempDir dir;
  MainWindow window(io::defaultProject(), nullptr, pipelineRunFunction(), qpath(dir / "l.sqlite"));
  window.runPresenter()->setDebounce(0);
  window.show();
  ASSERT_TRUE(test::waitFor([&] {
    auto* r = window.runPresenter();
    return !r->isBusy() && r->runsInFlight() == 0 && r->lastResult().belt != nullptr;
  }));
  QAction* action = nullptr;
  for (QAction* a : window.findChildren<QAction*>()) {
    if (a->shortcut() == QKeySequence(QStringLiteral("Ctrl+Shift+R"))) action = a;
  }
  ASSERT_NE(action, nullptr);
  EXPECT_TRUE(action->text().contains(QStringLiteral("Repor")));
  // An export of the run on screen is listed in its report.
  emit window.exporter()->exported(QStringLiteral("csv (signal u): belt.csv — 2270 samples"));
  EXPECT_EQ(window.reporter()->input().exports.size(), 1);
  const QString pdf = qpath(dir / "window.pdf");
  const auto pages = window.reporter()->writeTo(pdf);
  ASSERT_TRUE(pages) << pages.error().message;
  EXPECT_EQ(pdfPages(pdf), *pages);
  const QString text = pdfText(pdf);
  EXPECT_TRUE(text.contains(QString::fromStdString(io::defaultProject().name)));
  EXPECT_TRUE(text.contains(QStringLiteral("csv (signal u): belt.csv — 2270 samples")));
  // The model's Bode page (no measured frequency response shown: only that one).
  const ReportInput in = window.reporter()->input();
  ASSERT_EQ(in.bode.size(), 1u);
  EXPECT_TRUE(in.bode[0].spec.x_log);
  EXPECT_EQ(in.bode[0].spec.panels.front().id, QStringLiteral("magnitude"));
  EXPECT_TRUE(text.contains(QStringLiteral("Frequency response of the model")));
}

}  // namespace
}  // namespace flexteach::ui
