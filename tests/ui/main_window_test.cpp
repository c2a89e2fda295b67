// The main window with the real pipeline, driven through its widgets on the offscreen platform.
#include <gtest/gtest.h>

#include <QAction>
#include <QApplication>
#include <QClipboard>
#include <QLineEdit>
#include <QMessageBox>
#include <QSignalSpy>
#include <QTemporaryDir>
#include <QWheelEvent>
#include <fstream>

#include "flexteach/pipeline/run_belt.hpp"
#include "flexteach/ui/app/file_controller.hpp"
#include "flexteach/ui/app/settings.hpp"
#include "flexteach/ui/main_window.hpp"
#include "flexteach/ui/params/param_table.hpp"
#include "flexteach/ui/plot/plot_panel.hpp"
#include "flexteach/ui/presenters/project_document.hpp"
#include "flexteach/ui/views/metrics_view.hpp"
#include "flexteach/ui/views/number_spin_box.hpp"
#include "flexteach/ui/views/parameter_panel.hpp"
#include "ui_test_support.hpp"

namespace flexteach::ui {
namespace {

using test::waitFor;

QVector<double> toQ(const Eigen::VectorXd& v) { return QVector<double>(v.begin(), v.end()); }

// The metrics as text without the wall-clock "Run time" row, which differs from run to run.
QString resultText(const MetricsReport& report) {
  MetricsReport r = report;
  std::erase_if(r.rows,
                [](const MetricRow& row) { return row.name == QStringLiteral("Run time"); });
  return metricsText(r);
}

class MainWindowTest : public ::testing::Test {
 protected:
  void SetUp() override {
    window_ = std::make_unique<MainWindow>(io::defaultProject());
    window_->runPresenter()->setDebounce(0);
    window_->resize(1200, 800);
    window_->show();
    ASSERT_TRUE(waitIdle());
  }
  void TearDown() override {
    window_->document()->undoStack()->setClean();  // no "save changes?" on close
    window_.reset();
  }
  bool waitIdle() {
    return waitFor([this] {
      auto* r = window_->runPresenter();
      return !r->isBusy() && r->runsInFlight() == 0;
    });
  }
  // Types into a field as a user does: select, type, Enter.
  void type(const std::string& key, const QString& text) {
    auto* spin = qobject_cast<NumberSpinBox*>(window_->parameterPanel()->editor(key));
    ASSERT_NE(spin, nullptr) << key;
    spin->setFocus();
    spin->selectAll();
    QTest::keyClicks(spin, text);
    QTest::keyClick(spin, Qt::Key_Return);
  }
  QVector<double> graph(const QString& panel, const QString& series) {
    auto d = window_->plotPanel()->graphData(panel, series);
    return d ? d->second : QVector<double>{};
  }
  std::unique_ptr<MainWindow> window_;
};

TEST_F(MainWindowTest, EachExampleShowsTheCoresRunAndSpikes) {
  int belt_examples = 0;
  for (const io::ExampleProject& e : io::embeddedExamples()) {
    auto project = io::parseProject(e.json);
    ASSERT_TRUE(project) << e.file_name;
    if (project->kind != io::ProjectKind::kBelt) continue;
    ++belt_examples;
    ASSERT_TRUE(window_->files()->openExample(QString::fromUtf8(e.file_name.data())));
    ASSERT_TRUE(waitIdle());
    auto core = pipeline::runBelt(*project);
    ASSERT_TRUE(core) << core.error().message;
    const auto& c = core->compensated;
    EXPECT_EQ(graph("position", "r"), toQ(core->objective.pos)) << e.file_name;
    EXPECT_EQ(graph("position", "u"), toQ(c.u));
    EXPECT_EQ(graph("position", "load_ideal"), toQ(core->load_ideal));
    EXPECT_EQ(graph("velocity", "motor_vel"), toQ(c.motor_vel));
    EXPECT_EQ(graph("velocity", "load_vel_unc"), toQ(core->uncompensated.load_vel));
    EXPECT_EQ(graph("acceleration", "motor_acc"), toQ(c.motor_acc));
    EXPECT_EQ(graph("load_error", "load_error"), toQ(c.load_error));
    auto t = window_->plotPanel()->graphData("velocity", "motor_vel");
    ASSERT_TRUE(t);
    EXPECT_EQ(t->first, toQ(core->t()));
    const auto markers = window_->plotPanel()->markerPositions("stretch_rate");
    ASSERT_EQ(markers.size(), core->metrics.spikes.size());
    EXPECT_FALSE(markers.empty());
    for (std::size_t i = 0; i < markers.size(); ++i) {
      EXPECT_EQ(markers[i].first, core->metrics.spikes[i].t_peak);
      EXPECT_EQ(markers[i].second, core->metrics.spikes[i].peak);
    }
    EXPECT_EQ(window_->plotPanel()->markerPositions("velocity").size(), markers.size());
  }
  EXPECT_GE(belt_examples, 1);
}

TEST_F(MainWindowTest, AnEditReRunsAndUndoRestoresTheOldRun) {
  const QVector<double> before = graph("velocity", "motor_vel");
  const QString metrics_before = resultText(window_->metricsView()->report());
  const quint64 generation = window_->runPresenter()->acceptedGeneration();
  type("compensation.gamma", "200");
  ASSERT_TRUE(waitIdle());
  EXPECT_EQ(window_->document()->project().belt.compensation.gamma, 200.0);
  EXPECT_GT(window_->runPresenter()->acceptedGeneration(), generation);
  EXPECT_NE(graph("velocity", "motor_vel"), before);
  EXPECT_NE(resultText(window_->metricsView()->report()), metrics_before);
  EXPECT_TRUE(window_->isWindowModified());

  QAction* undo = nullptr;
  for (QAction* a : window_->findChildren<QAction*>()) {
    if (a->shortcut() == QKeySequence(QKeySequence::Undo)) undo = a;
  }
  ASSERT_NE(undo, nullptr);
  undo->trigger();
  ASSERT_TRUE(waitIdle());
  EXPECT_EQ(window_->document()->project().belt.compensation.gamma, 130.0);
  auto* spin =
      qobject_cast<NumberSpinBox*>(window_->parameterPanel()->editor("compensation.gamma"));
  EXPECT_EQ(spin->text(), "130");
  EXPECT_EQ(graph("velocity", "motor_vel"), before);
  EXPECT_EQ(resultText(window_->metricsView()->report()), metrics_before);
  EXPECT_FALSE(window_->isWindowModified());
}

// "1e400" + Enter: refused with a message at the field, the value and the run unchanged — not
// silently replaced by the old value.
TEST_F(MainWindowTest, ANonFiniteTypedValueIsRefusedVisibly) {
  auto* spin = qobject_cast<NumberSpinBox*>(window_->parameterPanel()->editor("drive.K_L"));
  ASSERT_NE(spin, nullptr);
  const double before = window_->document()->project().belt.drive.K_L;
  QSignalSpy rejected(spin, &NumberSpinBox::inputRejected);
  type("drive.K_L", "1e400");
  ASSERT_EQ(rejected.count(), 1);
  EXPECT_TRUE(spin->rejection().contains("1e400")) << spin->rejection().toStdString();
  EXPECT_TRUE(spin->rejection().contains(formatValue(before))) << spin->rejection().toStdString();
  EXPECT_EQ(window_->document()->project().belt.drive.K_L, before);
  type("drive.K_L", "41");
  EXPECT_EQ(rejected.count(), 1);
  EXPECT_TRUE(spin->rejection().isEmpty());
  ASSERT_TRUE(waitIdle());
  EXPECT_EQ(window_->document()->project().belt.drive.K_L, 41.0);
}

// The wheel over a field without focus scrolls the dock instead of changing the value (a 3 s
// arm run started by scrolling).
TEST_F(MainWindowTest, TheWheelChangesOnlyAFocusedField) {
  auto* spin = qobject_cast<NumberSpinBox*>(window_->parameterPanel()->editor("drive.K_L"));
  ASSERT_NE(spin, nullptr);
  window_->plotPanel()->setFocus();
  ASSERT_FALSE(spin->hasFocus());
  const double before = spin->value();
  const QPoint at = spin->rect().center();
  QWheelEvent wheel(at, spin->mapToGlobal(at), QPoint(), QPoint(0, 120), Qt::NoButton,
                    Qt::NoModifier, Qt::NoScrollPhase, false);
  QApplication::sendEvent(spin, &wheel);
  EXPECT_EQ(spin->value(), before);
  EXPECT_EQ(spin->focusPolicy(), Qt::StrongFocus);
  window_->activateWindow();
  QApplication::setActiveWindow(window_.get());
  spin->setFocus();
  ASSERT_TRUE(waitFor([&] { return spin->hasFocus(); }));
  QWheelEvent focused(at, spin->mapToGlobal(at), QPoint(), QPoint(0, 120), Qt::NoButton,
                      Qt::NoModifier, Qt::NoScrollPhase, false);
  QApplication::sendEvent(spin, &focused);
  EXPECT_NE(spin->value(), before);
  ASSERT_TRUE(waitIdle());
}

TEST_F(MainWindowTest, ASpinBoxDragIsOneUndoStep) {
  auto* spin = qobject_cast<NumberSpinBox*>(window_->parameterPanel()->editor("drive.J_L"));
  spin->setFocus();
  for (int i = 0; i < 5; ++i) QTest::keyClick(spin, Qt::Key_Up);
  ASSERT_TRUE(waitIdle());
  EXPECT_GT(window_->document()->project().belt.drive.J_L, 2.0e-5);
  EXPECT_EQ(window_->document()->undoStack()->count(), 1);
  window_->document()->undoStack()->undo();
  EXPECT_EQ(window_->document()->project().belt.drive.J_L, 2.0e-5);
}

TEST_F(MainWindowTest, AnInvalidValueIsShownAtTheFieldAndTheLastRunStays) {
  const QVector<double> before = graph("velocity", "motor_vel");
  const quint64 accepted = window_->runPresenter()->acceptedGeneration();
  type("drive.J_L", "-1e-5");
  ASSERT_TRUE(waitIdle());
  EXPECT_EQ(window_->document()->project().belt.drive.J_L, -1e-5);
  EXPECT_EQ(window_->parameterPanel()->errorText("drive.J_L"),
            "drive.J_L must be > 0 kg·m², got -1e-05");
  EXPECT_TRUE(window_->parameterPanel()->editor("drive.J_L")->property("invalid").toBool());
  EXPECT_EQ(graph("velocity", "motor_vel"), before);
  EXPECT_FALSE(window_->metricsView()->report().rows.empty());
  EXPECT_TRUE(window_->statusText().contains("drive.J_L"));
  EXPECT_NE(window_->runPresenter()->lastResult().belt, nullptr);
  (void)accepted;
  type("drive.J_L", "2e-5");
  ASSERT_TRUE(waitIdle());
  EXPECT_TRUE(window_->parameterPanel()->errorText("drive.J_L").isEmpty());
}

TEST_F(MainWindowTest, SaveAsThenOpenGivesTheSameProject) {
  QTemporaryDir dir;
  const QString path = dir.filePath("mine.json");
  type("drive.K_L", "40");
  ASSERT_TRUE(waitIdle());
  const std::string saved = io::serializeProject(window_->document()->project());
  ASSERT_TRUE(window_->files()->saveAsPath(path));
  EXPECT_FALSE(window_->isWindowModified());
  EXPECT_TRUE(window_->windowTitle().contains("mine.json"));
  EXPECT_EQ(RecentFiles::list().value(0), path);
  type("drive.K_L", "45");
  window_->document()->undoStack()->setClean();
  ASSERT_TRUE(window_->files()->openPath(path));
  ASSERT_TRUE(waitIdle());
  EXPECT_EQ(io::serializeProject(window_->document()->project()), saved);
  EXPECT_EQ(window_->document()->undoStack()->count(), 0);
}

// A project given on the command line (app/gui/main.cpp: loaded, then linked) is the window's
// file: its name in the title, Save (Ctrl+S) writes it without a file chooser; Save As has
// Ctrl+Shift+S on every platform.
TEST_F(MainWindowTest, AProjectFromTheCommandLineIsTheWindowsFile) {
  QTemporaryDir dir;
  const QString path = dir.filePath("axis 3.json");
  ASSERT_TRUE(io::saveProject(io::defaultProject(), path.toStdString()));
  window_->document()->linkFile(path);
  EXPECT_EQ(window_->document()->filePath(), path);
  EXPECT_TRUE(window_->windowTitle().contains("axis 3.json"))
      << window_->windowTitle().toStdString();
  EXPECT_FALSE(window_->isWindowModified());
  type("drive.K_L", "41");
  ASSERT_TRUE(waitIdle());
  EXPECT_TRUE(window_->isWindowModified());
  ASSERT_TRUE(window_->files()->save());  // no dialog: the linked file
  auto back = io::loadProject(path.toStdString());
  ASSERT_TRUE(back);
  EXPECT_EQ(back->belt.drive.K_L, 41.0);
  QAction* save_as = nullptr;
  QAction* save = nullptr;
  for (QAction* a : window_->findChildren<QAction*>()) {
    if (a->text() == QStringLiteral("Save &As…")) save_as = a;
    if (a->text() == QStringLiteral("&Save")) save = a;
  }
  ASSERT_NE(save_as, nullptr);
  ASSERT_NE(save, nullptr);
  EXPECT_EQ(save_as->shortcut(), QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_S));
  EXPECT_EQ(save->shortcut(), QKeySequence(Qt::CTRL | Qt::Key_S));
}

TEST_F(MainWindowTest, ACorruptFileShowsAnErrorAndKeepsTheProject) {
  QTemporaryDir dir;
  const QString path = dir.filePath("broken.json");
  std::ofstream(path.toStdString()) << R"({"format": "flexteach-project", "version": 1, "kind": )"
                                       R"("belt", "drive": {"Kp": "fast"}})";
  type("drive.Kp", "16");
  ASSERT_TRUE(waitIdle());
  const std::string before = io::serializeProject(window_->document()->project());
  EXPECT_FALSE(window_->files()->openPath(path));
  auto* box = window_->findChild<QMessageBox*>("errorDialog");
  ASSERT_NE(box, nullptr);
  EXPECT_TRUE(box->isVisible());
  EXPECT_TRUE(box->text().contains("broken.json")) << box->text().toStdString();
  EXPECT_TRUE(box->text().contains("drive.Kp")) << box->text().toStdString();
  EXPECT_EQ(io::serializeProject(window_->document()->project()), before);
  box->accept();
}

// The belt-only studies are disabled, with the reason, for arm and multi-axis projects — not
// offered and then failing after Run; Tune and Robustness work on a multi's belt axis.
TEST_F(MainWindowTest, BeltOnlyStudiesAreDisabledForOtherProjects) {
  const QStringList belt_only = {QStringLiteral("&Tune γ…"),
                                 QStringLiteral("&Robustness…"),
                                 QStringLiteral("&Identify Model…"),
                                 QStringLiteral("&Excitation…"),
                                 QStringLiteral("Compare Input &Shapers…"),
                                 QStringLiteral("Compare Trapezoid / S-&curve…")};
  auto actions = [&] {
    QList<QAction*> found;
    for (QAction* a : window_->findChildren<QAction*>()) {
      if (belt_only.contains(a->text())) found.push_back(a);
    }
    return found;
  };
  ASSERT_EQ(actions().size(), belt_only.size());
  for (QAction* a : actions()) EXPECT_TRUE(a->isEnabled()) << a->text().toStdString();
  ASSERT_TRUE(window_->files()->openExample("paper-arm.json"));
  for (QAction* a : actions()) {
    EXPECT_FALSE(a->isEnabled()) << a->text().toStdString();
    EXPECT_TRUE(a->toolTip().contains("arm project")) << a->toolTip().toStdString();
  }
  ASSERT_TRUE(waitIdle());
  ASSERT_TRUE(window_->files()->openExample("two-axis.json"));
  // Tune and Robustness study the selected belt axis of a multi project (issue 20.8).
  const QStringList per_axis = {QStringLiteral("&Tune γ…"), QStringLiteral("&Robustness…")};
  for (QAction* a : actions()) {
    if (per_axis.contains(a->text())) {
      EXPECT_TRUE(a->isEnabled()) << a->text().toStdString();
      continue;
    }
    EXPECT_FALSE(a->isEnabled()) << a->text().toStdString();
    EXPECT_TRUE(a->toolTip().contains("multi-axis")) << a->toolTip().toStdString();
  }
  ASSERT_TRUE(waitIdle());
  ASSERT_TRUE(window_->files()->openExample("paper-belt.json"));
  for (QAction* a : actions()) EXPECT_TRUE(a->isEnabled()) << a->text().toStdString();
  ASSERT_TRUE(waitIdle());
}

// The cursor readout goes when the mouse leaves the plot and with the project; the status bar
// never shows the previous project's summary while the next one computes.
TEST_F(MainWindowTest, CursorAndStatusDoNotOutliveTheirRunOrProject) {
  PlotPanel* plot = window_->plotPanel();
  plot->setCursorTime(0.1);
  EXPECT_FALSE(plot->readoutText().isEmpty());
  QEvent leave(QEvent::Leave);
  QApplication::sendEvent(plot->plot(), &leave);
  EXPECT_TRUE(plot->readoutText().isEmpty());
  plot->setCursorTime(0.1);
  const QString belt_summary = window_->statusText();
  ASSERT_TRUE(belt_summary.startsWith(QStringLiteral("move "))) << belt_summary.toStdString();
  ASSERT_TRUE(window_->files()->openExample("paper-arm.json"));
  EXPECT_TRUE(plot->readoutText().isEmpty());
  EXPECT_TRUE(window_->statusText().startsWith(QStringLiteral("Computing")))
      << window_->statusText().toStdString();
  ASSERT_TRUE(waitIdle());
  ASSERT_TRUE(waitFor([&] { return window_->statusText().startsWith(QStringLiteral("arm")); }));
}

TEST_F(MainWindowTest, MetricsAreCopiedAsText) {
  window_->copyMetrics();
  const QString text = QApplication::clipboard()->text();
  EXPECT_TRUE(text.contains("Velocity spikes")) << text.toStdString();
  EXPECT_TRUE(text.contains("Belt resonance f = ")) << text.toStdString();
  EXPECT_TRUE(text.contains("Residual vibration\n  compensated = ")) << text.toStdString();
}

}  // namespace
}  // namespace flexteach::ui

namespace flexteach::ui {
namespace {

TEST_F(MainWindowTest, TheArmExampleShowsHubTipAndRigidInput) {
  ASSERT_TRUE(window_->files()->openExample("paper-arm.json"));
  EXPECT_NE(window_->parameterPanel()->editor("arm.E"), nullptr);
  EXPECT_EQ(window_->parameterPanel()->editor("drive.J_L"), nullptr);
  ASSERT_TRUE(waitFor(
      [this] {
        auto* r = window_->runPresenter();
        return !r->isBusy() && r->runsInFlight() == 0;
      },
      120000));
  auto arm = window_->runPresenter()->lastResult().arm;
  ASSERT_NE(arm, nullptr) << window_->statusText().toStdString();
  EXPECT_EQ(graph("hub", "hub"), toQ(arm->hub));
  EXPECT_EQ(graph("tip", "tip_forward"), toQ(arm->tip_forward));
  EXPECT_EQ(graph("tip", "tip_rigid"), toQ(arm->tip_rigid));
  EXPECT_EQ(graph("motor", "motor"), toQ(arm->motor));
  EXPECT_TRUE(resultText(window_->metricsView()->report()).contains("Forward check"));
}

// Issue 23.4: the arm's Parameters dock says what the hub inversion used — the fast path, its
// bound and the cross-check's k — not only Hosono's starting k; the payload example warns of
// nothing.
TEST_F(MainWindowTest, TheArmDockShowsTheMethodAndSettingsUsed) {
  ASSERT_TRUE(window_->files()->openExample("paper-arm-payload.json"));
  ASSERT_TRUE(waitFor(
      [this] {
        auto* r = window_->runPresenter();
        return !r->isBusy() && r->runsInFlight() == 0 && r->lastResult().arm != nullptr;
      },
      120000));
  auto arm = window_->runPresenter()->lastResult().arm;
  ASSERT_EQ(arm->metrics.method, "residue_series");
  EXPECT_TRUE(arm->warnings.empty()) << arm->warnings.front().message;
  const QString note = window_->parameterPanel()->sectionNote(iltSection());
  EXPECT_TRUE(note.contains(QStringLiteral("residue series"))) << note.toStdString();
  EXPECT_TRUE(note.contains(QStringLiteral("k up to %1").arg(arm->metrics.ilt_k)))
      << note.toStdString();
  const QString text = resultText(window_->metricsView()->report());
  EXPECT_TRUE(text.contains(QStringLiteral("Check vs ILT"))) << text.toStdString();
  EXPECT_FALSE(text.contains(QStringLiteral("Tolerance met"))) << text.toStdString();
  EXPECT_TRUE(window_->statusText().contains(QStringLiteral("residue series")))
      << window_->statusText().toStdString();
  // The jerk-limited tip target is a field of the dock (issue 23.3), set by its example.
  ASSERT_TRUE(window_->files()->openExample("paper-arm-payload-scurve.json"));
  auto* j_max = qobject_cast<NumberSpinBox*>(window_->parameterPanel()->editor("tip_motion.j_max"));
  ASSERT_NE(j_max, nullptr);
  EXPECT_EQ(j_max->value(), 40.0);
  ASSERT_TRUE(waitFor(
      [this] {
        auto* r = window_->runPresenter();
        return !r->isBusy() && r->runsInFlight() == 0 && r->lastResult().arm != nullptr &&
               r->lastResult().arm->project.tip_motion.j_max.has_value();
      },
      120000));
  EXPECT_TRUE(window_->runPresenter()->lastResult().arm->warnings.empty());
  // A belt project has no such note.
  ASSERT_TRUE(window_->files()->openExample("paper-belt.json"));
  ASSERT_TRUE(waitIdle());
  ASSERT_TRUE(waitFor([this] { return window_->runPresenter()->lastResult().belt != nullptr; }));
  EXPECT_TRUE(window_->parameterPanel()->sectionNote(iltSection()).isEmpty());
}

}  // namespace
}  // namespace flexteach::ui
