// The experiment log in the GUI: the presenter on a real database (save, filter, notes and tags,
// trash, reopen, import and overlay a measurement) and the main window's Experiments view.
#include <gtest/gtest.h>

#include <QAction>
#include <QComboBox>
#include <QLineEdit>
#include <QSignalSpy>
#include <QTableWidget>
#include <QTemporaryDir>
#include <fstream>

#include "flexteach/pipeline/run_belt.hpp"
#include "flexteach/storage/experiment_log.hpp"
#include "flexteach/ui/app/experiments_controller.hpp"
#include "flexteach/ui/app/file_controller.hpp"
#include "flexteach/ui/main_window.hpp"
#include "flexteach/ui/plot/plot_panel.hpp"
#include "flexteach/ui/presenters/experiments_presenter.hpp"
#include "flexteach/ui/presenters/project_document.hpp"
#include "flexteach/ui/views/experiments_view.hpp"
#include "flexteach/ui/views/import_dialog.hpp"
#include "ui_fixtures.hpp"
#include "ui_test_support.hpp"

namespace flexteach::ui {
namespace {

using test::waitFor;

using test::paperRun;

class ExperimentsPresenterTest : public ::testing::Test {
 protected:
  void SetUp() override {
    ASSERT_TRUE(dir_.isValid());
    db_ = dir_.filePath(QStringLiteral("log/experiments.sqlite"));  // folder created on open
    presenter_.openDatabase(db_);
    ASSERT_TRUE(idle());
    ASSERT_TRUE(presenter_.isOpen());
  }
  bool idle() {
    return waitFor([this] { return presenter_.pending() == 0; });
  }
  std::int64_t saveOne() {
    QSignalSpy saved(&presenter_, &ExperimentsPresenter::runSaved);
    presenter_.saveRun(paperRun());
    EXPECT_TRUE(idle());
    EXPECT_EQ(saved.count(), 1);
    return saved.isEmpty() ? 0 : saved.at(0).at(0).toLongLong();
  }
  QTemporaryDir dir_;
  QString db_;
  ExperimentsPresenter presenter_;
};

TEST_F(ExperimentsPresenterTest, ASavedRunIsListedWithItsSeriesAndCanBeFound) {
  const std::int64_t id = saveOne();
  ASSERT_GT(id, 0);
  ASSERT_EQ(presenter_.runs().size(), 1u);
  const storage::RunSummary& row = presenter_.runs().front();
  EXPECT_EQ(row.id, id);
  EXPECT_EQ(row.kind, "belt");
  EXPECT_EQ(row.series_count, 22);  // r, ṙ, r̈, H·r and 9 each compensated and uncompensated
  // The stored series are the run's, bit for bit.
  auto log = storage::ExperimentLog::open(db_.toStdString());
  ASSERT_TRUE(log);
  auto load = log->loadSeries(id, "comp_load_pos");
  ASSERT_TRUE(load) << load.error().message;
  const RunOutcome again = paperRun();
  ASSERT_EQ(load->values.size(), static_cast<std::size_t>(again.belt->compensated.load_pos.size()));
  for (std::size_t k = 0; k < load->values.size(); ++k) {
    ASSERT_EQ(load->values[k], again.belt->compensated.load_pos[static_cast<Eigen::Index>(k)]);
  }

  presenter_.setFilter({.text = "no such run"});
  ASSERT_TRUE(idle());
  EXPECT_TRUE(presenter_.runs().empty());
  presenter_.setFilter({.kind = "belt"});
  ASSERT_TRUE(idle());
  EXPECT_EQ(presenter_.runs().size(), 1u);
}

TEST_F(ExperimentsPresenterTest, NotesTagsTrashAndRestore) {
  const std::int64_t id = saveOne();
  presenter_.setNotes(id, QStringLiteral("belt re-tensioned"));
  presenter_.setTags(id, {QStringLiteral("gamma130"), QStringLiteral(" site-A "), QString()});
  ASSERT_TRUE(idle());
  ASSERT_EQ(presenter_.runs().size(), 1u);
  EXPECT_EQ(presenter_.runs()[0].notes, "belt re-tensioned");
  EXPECT_EQ(presenter_.runs()[0].tags, (std::vector<std::string>{"gamma130", "site-A"}));
  presenter_.setFilter({.tag = "site-A"});
  ASSERT_TRUE(idle());
  EXPECT_EQ(presenter_.runs().size(), 1u);

  presenter_.setFilter({});
  presenter_.trashRuns({id});
  ASSERT_TRUE(idle());
  EXPECT_TRUE(presenter_.runs().empty());
  presenter_.setFilter({.trash = storage::TrashFilter::kOnly});
  ASSERT_TRUE(idle());
  ASSERT_EQ(presenter_.runs().size(), 1u);
  presenter_.restoreRuns({id});
  ASSERT_TRUE(idle());
  EXPECT_TRUE(presenter_.runs().empty());  // back out of the trash
  presenter_.setFilter({});
  ASSERT_TRUE(idle());
  EXPECT_EQ(presenter_.runs().size(), 1u);
  presenter_.trashRuns({id});
  presenter_.emptyTrash();
  presenter_.setFilter({.trash = storage::TrashFilter::kInclude});
  ASSERT_TRUE(idle());
  EXPECT_TRUE(presenter_.runs().empty());
}

TEST_F(ExperimentsPresenterTest, OpeningARunRestoresItsProject) {
  const std::int64_t id = saveOne();
  QSignalSpy restored(&presenter_, &ExperimentsPresenter::projectRestored);
  presenter_.openRun(id);
  ASSERT_TRUE(idle());
  ASSERT_EQ(restored.count(), 1);
  const auto project = restored.at(0).at(0).value<io::Project>();
  // The project as run, notes included: the same JSON, so the same project hash.
  EXPECT_EQ(io::serializeProject(project), io::serializeProject(io::defaultProject()));
  QSignalSpy failed(&presenter_, &ExperimentsPresenter::failed);
  presenter_.openRun(id + 100);
  ASSERT_TRUE(idle());
  EXPECT_EQ(failed.count(), 1);
}

TEST_F(ExperimentsPresenterTest, AMeasurementIsImportedAndOverlaidAndABadOneStoresNothing) {
  const std::int64_t id = saveOne();
  const RunOutcome run = paperRun();
  const auto& t = run.belt->t();
  const auto& load = run.belt->compensated.load_pos;
  const QString csv = dir_.filePath(QStringLiteral("scope.csv"));
  {
    std::ofstream out(csv.toStdString());
    out << "time [ms];load [rad]\n";
    for (Eigen::Index k = 0; k < t.size(); k += 4) {
      std::string line = std::to_string(t[k] * 1e3) + ";" + std::to_string(load[k]) + "\n";
      for (char& c : line) {
        if (c == '.') c = ',';  // decimal comma, as a German scope writes it
      }
      out << line;
    }
  }
  auto table = ExperimentsPresenter::previewLog(csv);
  ASSERT_TRUE(table) << table.error().message;
  EXPECT_TRUE(table->decimal_comma);
  const storage::ChannelMap map = storage::guessChannelMap(*table);
  ASSERT_TRUE(map.validate());
  QSignalSpy imported(&presenter_, &ExperimentsPresenter::measurementImported);
  presenter_.importMeasurement(id, csv, map);
  ASSERT_TRUE(idle());
  ASSERT_EQ(imported.count(), 1);
  ASSERT_EQ(presenter_.runs().size(), 1u);
  EXPECT_EQ(presenter_.runs()[0].measurement_count, 1);
  // The overlay holds the run's curves and the measured load position, in s and rad.
  ASSERT_EQ(presenter_.overlays().size(), 2u);
  const PlotOverlay& measured = presenter_.overlays()[1];
  EXPECT_TRUE(measured.legend.group.startsWith(QStringLiteral("meas")));
  ASSERT_FALSE(measured.curves.empty());
  EXPECT_EQ(measured.curves[0].first, QStringLiteral("position"));
  const PlotSeries& s = measured.curves[0].second;
  ASSERT_EQ(s.x.size(), (t.size() + 3) / 4);
  EXPECT_NEAR(s.x[10], t[40], 1e-9);
  EXPECT_NEAR(s.y[10], load[40], 1e-6);
  // The measurement is the simulation itself (to 6 decimals): no offset, errors ~1e-6 rad.
  const QString& cmp = presenter_.comparisonText();
  EXPECT_TRUE(cmp.contains(QStringLiteral("load_pos vs comp_load_pos"))) << cmp.toStdString();
  EXPECT_TRUE(cmp.contains(QStringLiteral("RMS error"))) << cmp.toStdString();

  const QString bad = dir_.filePath(QStringLiteral("bad.csv"));
  std::ofstream(bad.toStdString()) << "time [ms];load [rad]\n0;1\n0;2\n";  // time not increasing
  QSignalSpy failed(&presenter_, &ExperimentsPresenter::failed);
  presenter_.importMeasurement(id, bad,
                               storage::guessChannelMap(*ExperimentsPresenter::previewLog(bad)));
  ASSERT_TRUE(idle());
  EXPECT_EQ(failed.count(), 1);
  EXPECT_EQ(presenter_.runs()[0].measurement_count, 1);
}

// Issue 18: the import dialog shows what the import would refuse (the rule of `log compare`) and
// does not offer Import until the mapping is clean.
TEST(ImportDialogFindings, ANonFiniteCellOrARepeatedTimeIsShownBeforeImport) {
  const std::string csv = "time [ms],motor [deg],load [deg]\n0,0,0\n1,1,nan\n2,2,2\n2,3,3\n";
  auto table = io::parseLog(csv);
  ASSERT_TRUE(table) << table.error().message;
  ImportDialog dialog(QStringLiteral("bad.csv"), *table, storage::guessChannelMap(*table));
  dialog.setMappingCheck([&](const storage::ChannelMap& map) {
    return ExperimentsPresenter::importFindings(*table, map);
  });
  const QString text = dialog.findingsText();
  EXPECT_TRUE(text.contains(QStringLiteral("2 problem(s)"))) << text.toStdString();
  EXPECT_TRUE(text.contains(QStringLiteral("line 3"))) << text.toStdString();
  EXPECT_TRUE(text.contains(QStringLiteral("duplicate"))) << text.toStdString();
  EXPECT_FALSE(dialog.importEnabled());
  // Only the motor column, and a log without the repeated time: nothing to refuse.
  auto clean = io::parseLog("time [ms],motor [deg],load [deg]\n0,0,0\n1,1,nan\n2,2,2\n");
  ASSERT_TRUE(clean);
  ImportDialog ok(QStringLiteral("ok.csv"), *clean, storage::guessChannelMap(*clean));
  ok.setMappingCheck([&](const storage::ChannelMap& map) {
    return ExperimentsPresenter::importFindings(*clean, map);
  });
  EXPECT_FALSE(ok.findingsText().isEmpty());
  ok.columnBox(2)->setCurrentIndex(ok.columnBox(2)->findData(-1));  // load: (none)
  EXPECT_TRUE(ok.findingsText().isEmpty()) << ok.findingsText().toStdString();
  EXPECT_TRUE(ok.importEnabled());
}

TEST(ExperimentsPresenter, AFileThatIsNotALogIsRefusedAndLeftAlone) {
  QTemporaryDir dir;
  const QString path = dir.filePath(QStringLiteral("notes.sqlite"));
  std::ofstream(path.toStdString()) << "not a database, and not to be overwritten\n";
  ExperimentsPresenter presenter;
  QSignalSpy failed(&presenter, &ExperimentsPresenter::failed);
  presenter.openDatabase(path);
  ASSERT_TRUE(waitFor([&] { return presenter.pending() == 0; }));
  EXPECT_EQ(failed.count(), 1);
  EXPECT_FALSE(presenter.isOpen());
  std::ifstream in(path.toStdString());
  std::string first;
  std::getline(in, first);
  EXPECT_EQ(first, "not a database, and not to be overwritten");
  presenter.saveRun(paperRun());  // nothing open: an error, not a crash
  EXPECT_EQ(failed.count(), 2);
}

TEST(ExperimentsWindow, SaveRunShowsItInTheTableAndOverlayDrawsIt) {
  QTemporaryDir dir;
  MainWindow window(io::defaultProject(), nullptr, pipelineRunFunction(),
                    dir.filePath(QStringLiteral("experiments.sqlite")));
  window.runPresenter()->setDebounce(0);
  window.resize(1200, 900);
  window.show();
  ExperimentsPresenter* presenter = window.experiments()->presenter();
  auto idle = [&] {
    return waitFor([&] {
      return !window.runPresenter()->isBusy() && window.runPresenter()->runsInFlight() == 0 &&
             window.runPresenter()->lastResult().belt && presenter->pending() == 0;
    });
  };
  ASSERT_TRUE(idle());
  QAction* save = nullptr;
  for (QAction* a : window.findChildren<QAction*>()) {
    if (a->shortcut() == QKeySequence(QStringLiteral("Ctrl+L"))) save = a;
  }
  ASSERT_NE(save, nullptr);
  save->trigger();
  ASSERT_TRUE(idle());
  ExperimentsView* view = window.experiments()->view();
  ASSERT_EQ(view->table()->rowCount(), 1);
  const auto ids = view->selectedIds();  // the saved run is selected
  ASSERT_EQ(ids.size(), 1u);

  presenter->overlayRuns(ids);
  ASSERT_TRUE(idle());
  const QString series = QStringLiteral("log%1_comp_load_pos").arg(ids[0]);
  auto drawn = window.plotPanel()->graphData(QStringLiteral("position"), series);
  ASSERT_TRUE(drawn);
  const auto& run = *window.runPresenter()->lastResult().belt;
  ASSERT_EQ(drawn->second.size(), run.compensated.load_pos.size());
  EXPECT_EQ(drawn->second.back(), run.compensated.load_pos[run.compensated.load_pos.size() - 1]);

  view->searchField()->setText(QStringLiteral("zzz"));
  ASSERT_TRUE(idle());
  EXPECT_EQ(view->table()->rowCount(), 0);
  window.document()->undoStack()->setClean();
}

// A multi-axis run is saved as one run (Save Run said "there is no run" before), its axes'
// series grouped by axis.
TEST(ExperimentsWindow, SaveRunStoresAMultiAxisRun) {
  QTemporaryDir dir;
  MainWindow window(io::defaultProject(), nullptr, pipelineRunFunction(),
                    dir.filePath(QStringLiteral("experiments.sqlite")));
  window.runPresenter()->setDebounce(0);
  window.resize(1200, 900);
  window.show();
  ExperimentsPresenter* presenter = window.experiments()->presenter();
  ASSERT_TRUE(window.files()->openExample("two-axis.json"));
  ASSERT_TRUE(waitFor(
      [&] {
        return !window.runPresenter()->isBusy() && window.runPresenter()->runsInFlight() == 0 &&
               window.runPresenter()->lastResult().multi && presenter->pending() == 0;
      },
      60000));
  QSignalSpy saved(presenter, &ExperimentsPresenter::runSaved);
  window.experiments()->saveCurrentRun();
  ASSERT_TRUE(waitFor([&] { return saved.count() == 1 && presenter->pending() == 0; }));
  auto log = storage::ExperimentLog::open(
      dir.filePath(QStringLiteral("experiments.sqlite")).toStdString());
  ASSERT_TRUE(log);
  auto run = log->loadRun(saved.at(0).at(0).toLongLong());
  ASSERT_TRUE(run) << run.error().message;
  EXPECT_EQ(run->kind, "multi");
  const auto& multi = *window.runPresenter()->lastResult().multi;
  for (const auto& axis : multi.axes) {
    const std::string prefix = "axes/" + axis.name + "/";
    bool found = false;
    for (const auto& s : run->series) found = found || s.name.rfind(prefix, 0) == 0;
    EXPECT_TRUE(found) << prefix;
  }
  window.document()->undoStack()->setClean();
}

}  // namespace
}  // namespace flexteach::ui
