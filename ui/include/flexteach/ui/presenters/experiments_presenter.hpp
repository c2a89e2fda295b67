#pragma once
// The experiment log behind the Experiments view: the run table with its filter, saving the
// current run, reopening a stored run's project, notes and tags, the trash, importing a measured
// log onto a run, and the curves overlaid on the preview.
//
// Threads: the log is one SQLite connection, used only on this presenter's own one-thread pool,
// so queries never block the GUI thread and never run two at a time. Every query's result comes
// back to the GUI thread; a table result older than the latest refresh is dropped.

#include <cstdint>
#include <memory>
#include <optional>
#include <vector>

#include <QObject>
#include <QString>
#include <QStringList>
#include "flexteach/ui/presenters/background_job.hpp"

#include "flexteach/io/log_import.hpp"
#include "flexteach/io/project.hpp"
#include "flexteach/storage/measurement_import.hpp"
#include "flexteach/storage/records.hpp"
#include "flexteach/ui/plot/plot_spec.hpp"
#include "flexteach/ui/presenters/run_presenter.hpp"

namespace flexteach::storage {
class ExperimentLog;
}

namespace flexteach::ui {

// Curves from the log drawn over the live run: one legend entry, curves in named panels.
struct PlotOverlay {
  LegendEntry legend;
  std::vector<std::pair<QString, PlotSeries>> curves;  // panel id → series
};

// Adds the overlays' curves to the panels of `spec` that exist, and their legend entries.
void addOverlays(PlotSpec& spec, const std::vector<PlotOverlay>& overlays);

class ExperimentsPresenter : public QObject {
  Q_OBJECT
 public:
  explicit ExperimentsPresenter(QObject* parent = nullptr);
  ~ExperimentsPresenter() override;

  // Opens (creating it and its folder) the database; replaces the one open. Asynchronous:
  // databaseChanged() or failed().
  void openDatabase(const QString& path);
  [[nodiscard]] QString databasePath() const { return path_; }
  [[nodiscard]] bool isOpen() const { return static_cast<bool>(log_); }

  // Runs the filter (on the worker) and replaces the table: runsChanged().
  void setFilter(const storage::RunFilter& filter);
  [[nodiscard]] const storage::RunFilter& filter() const { return filter_; }
  void refresh();
  [[nodiscard]] const std::vector<storage::RunSummary>& runs() const { return runs_; }

  // Stores the run (project, parameters, metrics, every series): runSaved(id).
  void saveRun(const RunOutcome& outcome);
  // Stores any record (a study: tune, robustness): runSaved(id).
  void saveRecord(storage::RunRecord record);
  // Reads the run's project: projectRestored(project, id); a run without one fails.
  void openRun(std::int64_t id);
  void setNotes(std::int64_t id, const QString& notes);
  void setTags(std::int64_t id, const QStringList& tags);
  void trashRuns(const std::vector<std::int64_t>& ids);
  void restoreRuns(const std::vector<std::int64_t>& ids);
  void emptyTrash();

  // Measured logs. previewLog parses the file (pure, any thread) for the import dialog.
  [[nodiscard]] static Result<io::LogTable> previewLog(const QString& file);
  // What the import would refuse with this mapping (storage::checkMappedColumns, the rule of
  // `log compare`): "" when nothing, else the count and the first findings, one a line.
  [[nodiscard]] static QString importFindings(const io::LogTable& table,
                                              const storage::ChannelMap& map);
  // Imports onto the run (nothing is stored on error), then overlays it: measurementImported.
  void importMeasurement(std::int64_t run_id, const QString& file, const storage::ChannelMap& map);

  // Reads the run's latest measurement: measurementLoaded(record), or failed() (none, …).
  void loadLatestMeasurement(std::int64_t run_id);

  // Reads the run with its series and its latest measurement: runMeasurementLoaded(run,
  // measurement), or failed() (no such run, no measurement).
  void loadRunWithMeasurement(std::int64_t run_id);

  // Overlays the selected runs' motor and load curves and their latest measurement each.
  void overlayRuns(const std::vector<std::int64_t>& ids);
  void clearOverlays();
  [[nodiscard]] const std::vector<PlotOverlay>& overlays() const { return overlays_; }
  // Text of the measured-vs-simulated comparison of the last overlay ("" when none).
  [[nodiscard]] const QString& comparisonText() const { return comparison_; }

  // Records an export in the log (what, where, settings), linked to the run when that run was
  // saved from this window: exportRecorded(id), or failed(). Without a database: nothing.
  void recordExport(const RunOutcome& run, const storage::ExportRecord& record);
  // The log id of `run` when it was saved here, else nullopt.
  [[nodiscard]] std::optional<std::int64_t> savedRunId(const RunOutcome& run) const;

  // Maintenance: info() with the outcome, or failed().
  void backup(const QString& destination);
  void check();

  // Queries submitted and not yet back on the GUI thread (tests wait for 0).
  [[nodiscard]] int pending() const { return job_.pending(); }

 signals:
  void databaseChanged(const QString& path);
  void runsChanged();
  void runSaved(qint64 id);
  void projectRestored(const flexteach::io::Project& project, qint64 id);
  void measurementImported(qint64 run_id, qint64 measurement_id);
  void measurementLoaded(const flexteach::storage::MeasurementRecord& measurement);
  void runMeasurementLoaded(std::shared_ptr<const flexteach::storage::RunRecord> run,
                            std::shared_ptr<const flexteach::storage::MeasurementRecord> m);
  void overlaysChanged();
  void exportRecorded(qint64 id);
  void info(const QString& message);
  void failed(const QString& message);

 private:
  // Runs `work(log)` on the worker and `done(result)` on the GUI thread.
  template <typename T, typename Work, typename Done>
  void submit(Work work, Done done);
  void modifyAndRefresh(std::function<Result<void>(storage::ExperimentLog&)> change);

  std::shared_ptr<storage::ExperimentLog> log_;
  QString path_;
  storage::RunFilter filter_;
  std::vector<storage::RunSummary> runs_;
  std::vector<PlotOverlay> overlays_;
  QString comparison_;
  quint64 list_generation_ = 0;
  std::shared_ptr<const void> saved_run_;  // the run last saved (kept alive), and its id
  std::int64_t saved_run_id_ = 0;
  BackgroundJob job_;  // last: destroyed first, waiting for the query in flight
};

}  // namespace flexteach::ui

Q_DECLARE_METATYPE(flexteach::io::Project)
