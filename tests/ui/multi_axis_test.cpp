// Multi-axis projects in the GUI: edited axis by axis (keys "axes[i]."), run by runMulti, plotted
// with one legend group per axis, metrics per axis and for the load-inertia study.
#include <gtest/gtest.h>

#include <QAction>
#include <QComboBox>
#include <QFile>
#include <QFileInfo>
#include <QSignalSpy>
#include <QTemporaryDir>
#include <cmath>

#include "flexteach/pipeline/run_multi.hpp"
#include "flexteach/ui/app/export_controller.hpp"
#include "flexteach/ui/app/report_controller.hpp"
#include "flexteach/ui/main_window.hpp"
#include "flexteach/ui/params/param_table.hpp"
#include "flexteach/ui/plot/plot_panel.hpp"
#include "flexteach/ui/presenters/export_presenter.hpp"
#include "flexteach/ui/presenters/multi_view_model.hpp"
#include "flexteach/ui/presenters/project_document.hpp"
#include "flexteach/ui/presenters/study_presenter.hpp"
#include "flexteach/ui/views/export_dialog.hpp"
#include "flexteach/ui/views/metrics_view.hpp"
#include "flexteach/ui/views/number_spin_box.hpp"
#include "flexteach/ui/views/parameter_panel.hpp"
#include "ui_test_support.hpp"

namespace flexteach::ui {
namespace {

using test::waitFor;

io::Project twoAxis() {
  for (const io::ExampleProject& e : io::embeddedExamples()) {
    if (e.file_name == "two-axis.json") {
      auto p = io::parseProject(e.json);
      if (p) return *p;
    }
  }
  ADD_FAILURE() << "two-axis.json is not embedded";
  return {};
}

TEST(MultiAxisParams, AxisKeysReadAndWriteTheirAxis) {
  io::Project p = twoAxis();
  ASSERT_EQ(p.kind, io::ProjectKind::kMulti);
  EXPECT_EQ(paramValue(p, "axes[1].drive.K_L"), 1.0);
  EXPECT_EQ(paramValue(p, "axes[0].drive.K_L"), 51.3);
  EXPECT_TRUE(std::isnan(paramValue(p, "axes[2].drive.K_L")));  // no such axis
  EXPECT_TRUE(std::isnan(paramValue(p, "drive.K_L")));          // not an axis key
  ASSERT_TRUE(setParamValue(p, "axes[1].drive.K_L", 2.5));
  EXPECT_EQ(p.multi.axes[1].belt.drive.K_L, 2.5);
  EXPECT_EQ(p.multi.axes[0].belt.drive.K_L, 51.3);
  EXPECT_TRUE(p.multi.axes[1].load_inertia_table.has_value());  // the rest of the axis is kept
  EXPECT_FALSE(setParamValue(p, "axes[1].nonsense", 1.0));
  auto field = splitAxisKey("axes[12].motion.v_max");
  ASSERT_TRUE(field);
  EXPECT_EQ(field->axis, 12u);
  EXPECT_EQ(field->key, "motion.v_max");
  EXPECT_FALSE(splitAxisKey("axes[x].motion.v_max"));
  EXPECT_FALSE(splitAxisKey("axes[].motion.v_max"));
}

TEST(MultiAxisParams, ErrorsNameTheAxisField) {
  io::Project p = twoAxis();
  p.multi.axes[1].belt.drive.J_L = -1.0;
  const auto errors = validationErrors(p);
  ASSERT_EQ(errors.count("axes[1].drive.J_L"), 1u);
  EXPECT_NE(errors.at("axes[1].drive.J_L").find("J_L"), std::string::npos);
  // The panel on axis 1 marks its field; on axis 0 the message is general and names the axis.
  EXPECT_EQ(panelErrors(errors, "axes[1].").count("drive.J_L"), 1u);
  const auto on_base = panelErrors(errors, "axes[0].");
  ASSERT_EQ(on_base.count(""), 1u);
  EXPECT_NE(on_base.at("").find("axes[1].drive.J_L"), std::string::npos);
}

TEST(MultiAxisParams, ErrorsCarryTheAxisFieldPath) {
  // The project's own check: the axis' section error under the axis' path.
  io::Project p = twoAxis();
  p.multi.axes[1].belt.motion.v_max = -1.0;
  const auto v = p.validate();
  ASSERT_FALSE(v);
  EXPECT_EQ(v.error().field, "axes[1].motion.v_max");
  EXPECT_EQ(markedField(io::ProjectKind::kMulti, v.error()), "axes[1].motion.v_max");
  // A run's error keeps its "axes[1] (wrist): " label in the message; the field is the path.
  const Error run{ErrorCode::kInfeasible, "axes[1] (wrist): motion.v_max must be > 0",
                  "axes[1].motion.v_max"};
  EXPECT_EQ(markedField(io::ProjectKind::kMulti, run), "axes[1].motion.v_max");
  // No field, or one the axis tables do not show: nothing is marked, whatever the text says.
  EXPECT_EQ(markedField(io::ProjectKind::kMulti,
                        Error{ErrorCode::kInvalidArgument, "axes[0].drive.K_L must be > 0"}),
            "");
  EXPECT_EQ(markedField(io::ProjectKind::kMulti, Error{ErrorCode::kInvalidArgument, "",
                                                       "axes[1].load_inertia_table.J_L[2]"}),
            "");
  EXPECT_EQ(markedField(io::ProjectKind::kMulti,
                        Error{ErrorCode::kInvalidArgument, "", "axes[1].tip_motion.T"}),
            "axes[1].tip_motion.T");
}

TEST(MultiAxisDocument, EditsAreUndoableAndShowTheirAxis) {
  ProjectDocument doc;
  doc.reset(twoAxis(), QString());
  EXPECT_EQ(doc.activeAxis(), 0u);
  EXPECT_EQ(doc.keyPrefix(), "axes[0].");
  doc.setParameter("axes[1].drive.K_L", 3.0, -1);
  EXPECT_EQ(doc.project().multi.axes[1].belt.drive.K_L, 3.0);
  EXPECT_EQ(doc.activeAxis(), 1u);  // the edit's axis is shown
  doc.setActiveAxis(0);
  doc.undoStack()->undo();
  EXPECT_EQ(doc.project().multi.axes[1].belt.drive.K_L, 1.0);
  EXPECT_EQ(doc.activeAxis(), 1u);
  doc.setActiveAxis(7);  // out of range: ignored
  EXPECT_EQ(doc.activeAxis(), 1u);
}

TEST(MultiAxisWindow, RunsPlotsEveryAxisAndEditsTheChosenOne) {
  MainWindow window(twoAxis());
  window.runPresenter()->setDebounce(0);
  window.resize(1400, 900);
  window.show();
  auto idle = [&] {
    auto* r = window.runPresenter();
    return !r->isBusy() && r->runsInFlight() == 0 && r->lastResult().multi != nullptr;
  };
  ASSERT_TRUE(waitFor(idle, 60000));
  const auto run = window.runPresenter()->lastResult().multi;
  ASSERT_EQ(run->axes.size(), 2u);
  // The plots are the core's series, one group per axis.
  auto base = window.plotPanel()->graphData(QStringLiteral("taught"), QStringLiteral("base"));
  ASSERT_TRUE(base);
  const auto& u = run->axes[0].belt->compensated.u;
  ASSERT_EQ(base->second.size(), u.size());
  EXPECT_EQ(base->second[100], u[100]);
  EXPECT_TRUE(window.plotPanel()->graphData(QStringLiteral("torque"), QStringLiteral("wrist")));
  // Metrics: the synchronisation and the load-inertia study.
  const QString text = metricsText(window.metricsView()->report());
  EXPECT_TRUE(text.contains(QStringLiteral("Common move time"))) << text.toStdString();
  EXPECT_TRUE(text.contains(QStringLiteral("Load inertia wrist")));
  EXPECT_TRUE(text.contains(QStringLiteral("Safe γ")));
  // Issue 22: an edit's re-run leaves the costly safe-γ search out; Run → Search Safe γ does it.
  EXPECT_TRUE(text.contains(QStringLiteral("not searched"))) << text.toStdString();
  ASSERT_TRUE(run->axes[1].inertia);
  EXPECT_FALSE(run->axes[1].inertia->safe_gamma_searched);
  QAction* search = nullptr;
  for (QAction* a : window.findChildren<QAction*>()) {
    if (a->text().startsWith(QStringLiteral("Search &Safe γ"))) search = a;
  }
  ASSERT_NE(search, nullptr);
  ASSERT_TRUE(search->isEnabled());
  search->trigger();
  ASSERT_TRUE(waitFor(
      [&] {
        const auto m = window.runPresenter()->lastResult().multi;
        return idle() && m && m->axes[1].inertia && m->axes[1].inertia->safe_gamma_searched;
      },
      60000));
  const QString searched = metricsText(window.metricsView()->report());
  EXPECT_FALSE(searched.contains(QStringLiteral("not searched"))) << searched.toStdString();

  // The axis chooser: choose the wrist, its K_L shows, an edit changes the wrist only.
  QComboBox* box = window.parameterPanel()->axisBox();
  ASSERT_TRUE(box->isVisibleTo(&window));
  ASSERT_EQ(box->count(), 2);
  EXPECT_EQ(box->itemText(1), QStringLiteral("wrist (belt)"));
  emit window.parameterPanel()->axisSelected(1);
  EXPECT_EQ(window.document()->activeAxis(), 1u);
  auto* k = qobject_cast<NumberSpinBox*>(window.parameterPanel()->editor("drive.K_L"));
  ASSERT_NE(k, nullptr);
  EXPECT_EQ(k->value(), 1.0);
  emit window.parameterPanel()->editRequested(QStringLiteral("drive.K_L"), 1.5, 1);
  EXPECT_EQ(window.document()->project().multi.axes[1].belt.drive.K_L, 1.5);
  EXPECT_EQ(window.document()->project().multi.axes[0].belt.drive.K_L, 51.3);
  ASSERT_TRUE(waitFor(
      [&] {
        auto last = window.runPresenter()->lastResult().multi;
        return idle() && last && last->axes[1].project.belt.drive.K_L == 1.5;
      },
      60000));
  // An invalid value marks the wrist's field and keeps the last run on screen.
  emit window.parameterPanel()->editRequested(QStringLiteral("drive.J_M"), -1.0, 2);
  ASSERT_TRUE(waitFor([&] { return !window.runPresenter()->fieldErrors().empty(); }));
  EXPECT_FALSE(window.parameterPanel()->errorText("drive.J_M").isEmpty());
  window.document()->undoStack()->undo();
  window.document()->undoStack()->undo();  // K_L back to the example's
  EXPECT_EQ(window.document()->project().multi.axes[1].belt.drive.K_L, 1.0);

  // File → Export: every axis, with the dialog's settings (csv: one column per axis; CiA 402:
  // a file per axis).
  ASSERT_TRUE(waitFor(idle, 60000));
  {
    const auto multi = window.runPresenter()->lastResult().multi;
    RunOutcome first;
    first.belt = std::shared_ptr<const pipeline::BeltRun>(multi, &*multi->axes[0].belt);
    first.project = std::shared_ptr<const io::Project>(multi, &multi->axes[0].project);
    ExportPresenter presenter(first);
    ExportDialog dialog(&presenter);
    QTemporaryDir tmp;
    const QString csv = tmp.filePath(QStringLiteral("all.csv"));
    ASSERT_TRUE(window.exporter()->exportTo(dialog, csv));
    QFile f(csv);
    ASSERT_TRUE(f.open(QIODevice::ReadOnly));
    const QString table = QString::fromUtf8(f.readAll());
    EXPECT_TRUE(table.contains(QStringLiteral("base_")) && table.contains(QStringLiteral("wrist_")))
        << table.left(2000).toStdString();
    io::exporting::ExportParams p = presenter.params();
    p.format = io::exporting::Format::kCia402;
    p.unit = io::exporting::Unit::kCounts;
    p.counts_per_rev = 131072;
    p.cia402.exponent = -5;  // 250 µs = 25 × 10^-5 s (the default -3 cannot encode it)
    presenter.setParams(p);
    ASSERT_TRUE(window.exporter()->exportTo(dialog, tmp.filePath(QStringLiteral("axis.csv"))));
    EXPECT_TRUE(QFileInfo::exists(tmp.filePath(QStringLiteral("axis-base.csv"))));
    EXPECT_TRUE(QFileInfo::exists(tmp.filePath(QStringLiteral("axis-wrist.csv"))));
  }

  // The commissioning report is single-axis: a clear refusal, no misleading PDF.
  {
    QTemporaryDir tmp;
    auto pages = window.reporter()->writeTo(tmp.filePath(QStringLiteral("r.pdf")));
    ASSERT_FALSE(pages);
    EXPECT_EQ(pages.error().code, ErrorCode::kUnsupported);
    EXPECT_FALSE(QFileInfo::exists(tmp.filePath(QStringLiteral("r.pdf"))));
  }

  const QString dir = qEnvironmentVariable("FLEXTEACH_SHOT_DIR");
  if (!dir.isEmpty()) {
    ASSERT_TRUE(waitFor(idle, 60000));
    for (int i = 0; i < 5; ++i) QCoreApplication::processEvents();
    window.plotPanel()->finishDraft();
    window.grab().save(dir + QStringLiteral("/multi-axis.png"));
  }
  window.document()->undoStack()->setClean();
}

// Issue 20.8: Tune γ studies the selected belt axis as the multi run runs it, and Use γ sets that
// axis' γ only, even after another axis is selected.
TEST(MultiAxisStudies, TuneRunsOnTheSelectedAxisAndAppliesItsGamma) {
  ProjectDocument doc;
  doc.reset(twoAxis(), QString());
  doc.setActiveAxis(1);  // the wrist
  StudyPresenter presenter(&doc);
  auto study = presenter.studyProject();
  ASSERT_TRUE(study) << study.error().message;
  auto expected = pipeline::synchronisedAxisProject(doc.project(), 1);
  ASSERT_TRUE(expected);
  EXPECT_EQ(io::serializeProject(*study), io::serializeProject(*expected));
  EXPECT_EQ(study->kind, io::ProjectKind::kBelt);

  QSignalSpy done(&presenter, &StudyPresenter::tuneFinished);
  pipeline::TuneParams tp;
  tp.scan_points = 7;
  presenter.runTune(tp);
  ASSERT_TRUE(waitFor([&] { return done.count() == 1; }, 60000));
  ASSERT_TRUE(presenter.tuneResult());
  // The study's figures are those of the synchronised wrist: its project γ is the wrist's.
  ASSERT_TRUE(presenter.tuneResult()->project_point);
  EXPECT_EQ(presenter.tuneResult()->project_point->gamma,
            doc.project().multi.axes[1].belt.compensation.gamma);
  ASSERT_TRUE(presenter.tuneResult()->recommended);
  const double base_gamma = doc.project().multi.axes[0].belt.compensation.gamma;
  doc.setActiveAxis(0);
  ASSERT_TRUE(presenter.applyRecommendedGamma());
  EXPECT_EQ(doc.project().multi.axes[1].belt.compensation.gamma, *presenter.gammaToApply());
  EXPECT_EQ(doc.project().multi.axes[0].belt.compensation.gamma, base_gamma);
  EXPECT_EQ(presenter.projectGamma(), presenter.gammaToApply());
}

TEST(MultiAxisViewModel, AxisLabelsAndPlotGroups) {
  const io::Project p = twoAxis();
  EXPECT_EQ(axisLabels(p),
            (QStringList{QStringLiteral("base (belt)"), QStringLiteral("wrist (belt)")}));
  EXPECT_TRUE(axisLabels(io::defaultProject()).isEmpty());
  pipeline::MultiRunOptions options;
  options.safe_gamma = false;
  auto run = pipeline::runMulti(p, options);
  ASSERT_TRUE(run) << run.error().message;
  const PlotSpec spec = multiPlotSpec(*run);
  ASSERT_EQ(spec.legend.size(), 2u);
  EXPECT_EQ(spec.legend[1].group, QStringLiteral("wrist"));
  for (const auto& panel : spec.panels) {
    EXPECT_TRUE(panel.y_label.contains(QLatin1Char('[')));
    EXPECT_EQ(panel.series.size(), 2u) << panel.id.toStdString();
  }
  const MetricsReport report = multiMetricsReport(*run);
  EXPECT_FALSE(report.rows.empty());
  for (const auto& row : report.rows) {
    if (row.name == QStringLiteral("Common move time")) {
      EXPECT_EQ(row.value, formatQuantity(run->move_time));
      EXPECT_EQ(row.unit, QStringLiteral("s"));
    }
  }
}

}  // namespace
}  // namespace flexteach::ui
