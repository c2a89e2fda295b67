#include "flexteach/ui/presenters/experiments_presenter.hpp"

#include <QDir>
#include <algorithm>

#include "flexteach/pipeline/run_records.hpp"
#include "flexteach/storage/experiment_log.hpp"
#include "flexteach/ui/presenters/experiments_overlay.hpp"
#include "text.hpp"

namespace flexteach::ui {

void addOverlays(PlotSpec& spec, const std::vector<PlotOverlay>& overlays) {
  for (const PlotOverlay& o : overlays) {
    bool used = false;
    for (const auto& [panel_id, series] : o.curves) {
      for (PlotPanelSpec& panel : spec.panels) {
        if (panel.id != panel_id) continue;
        panel.series.push_back(series);
        used = true;
      }
    }
    if (used) spec.legend.push_back(o.legend);
  }
}

// One connection, one query at a time, every write kept: a queue on a thread of its own.
ExperimentsPresenter::ExperimentsPresenter(QObject* parent)
    : QObject(parent), job_({}, {JobPolicy::kQueue, 1}) {}

ExperimentsPresenter::~ExperimentsPresenter() = default;  // the job waits for its queries

template <typename T, typename Work, typename Done>
void ExperimentsPresenter::submit(Work work, Done done) {
  if (!log_) {
    emit failed(tr("No experiment database is open (Experiments → Database…)"));
    return;
  }
  using Value = typename T::value_type;
  job_.submit<Value>(
      this,
      [log = log_, work = std::move(work)](const std::atomic<bool>*, quint64) mutable -> T {
        return work(*log);
      },
      std::move(done));
}

void ExperimentsPresenter::openDatabase(const QString& path) {
  const std::string file = QDir::cleanPath(path).toStdString();
  using Log = std::shared_ptr<storage::ExperimentLog>;
  job_.submit<Log>(
      this,
      [file](const std::atomic<bool>*, quint64) -> Result<Log> {
        auto log = storage::ExperimentLog::open(file);
        if (!log) return tl::unexpected(log.error());
        return std::make_shared<storage::ExperimentLog>(std::move(*log));
      },
      [this, path](Result<Log> opened) {
        if (!opened) {
          emit failed(tr("Cannot open the experiment database %1: %2")
                          .arg(QDir::toNativeSeparators(path), utf8Text(opened.error().message)));
          return;
        }
        log_ = std::move(*opened);
        path_ = path;
        runs_.clear();
        overlays_.clear();
        comparison_.clear();
        emit databaseChanged(path_);
        emit overlaysChanged();
        refresh();
      });
}

void ExperimentsPresenter::setFilter(const storage::RunFilter& filter) {
  filter_ = filter;
  refresh();
}

void ExperimentsPresenter::refresh() {
  const quint64 generation = ++list_generation_;
  submit<Result<std::vector<storage::RunSummary>>>(
      [filter = filter_](storage::ExperimentLog& log) { return log.listRuns(filter); },
      [this, generation](Result<std::vector<storage::RunSummary>> runs) {
        if (generation != list_generation_) return;  // a newer filter is on its way
        if (!runs) {
          emit failed(utf8Text(runs.error().message));
          return;
        }
        runs_ = std::move(*runs);
        emit runsChanged();
      });
}

void ExperimentsPresenter::saveRecord(storage::RunRecord record) {
  const std::string kind = record.kind;
  submit<Result<std::int64_t>>(
      [record = std::move(record)](storage::ExperimentLog& log) { return log.addRun(record); },
      [this, kind](Result<std::int64_t> id) {
        if (!id) {
          emit failed(tr("The study was not saved: %1").arg(utf8Text(id.error().message)));
          return;
        }
        emit runSaved(*id);
        emit info(tr("Study #%1 (%2) saved to the experiment log")
                      .arg(*id)
                      .arg(QString::fromStdString(kind)));
        refresh();
      });
}

void ExperimentsPresenter::saveRun(const RunOutcome& outcome) {
  if (!outcome.belt && !outcome.arm && !outcome.multi) {
    emit failed(tr("There is no valid run to save"));
    return;
  }
  std::shared_ptr<const void> key = outcome.belt;
  if (!key) key = outcome.arm;
  if (!key) key = outcome.multi;
  submit<Result<std::int64_t>>(
      [outcome](storage::ExperimentLog& log) -> Result<std::int64_t> {
        auto record = runRecord(outcome);
        if (!record) return fail(record.error());
        return log.addRun(*record);
      },
      [this, key](Result<std::int64_t> id) {
        if (!id) {
          emit failed(tr("The run was not saved: %1").arg(utf8Text(id.error().message)));
          return;
        }
        saved_run_ = key;
        saved_run_id_ = *id;
        emit runSaved(*id);
        emit info(tr("Run #%1 saved to the experiment log").arg(*id));
        refresh();
      });
}

void ExperimentsPresenter::openRun(std::int64_t id) {
  submit<Result<io::Project>>(
      [id](storage::ExperimentLog& log) -> Result<io::Project> {
        auto run = log.loadRun(id, /*with_series=*/false);
        if (!run) return tl::unexpected(run.error());
        if (!run->project_json) {
          return fail(ErrorCode::kInvalidArgument,
                      "run " + std::to_string(id) + " has no project to open");
        }
        return io::parseProject(*run->project_json);
      },
      [this, id](Result<io::Project> project) {
        if (!project) {
          emit failed(tr("Cannot open run #%1: %2").arg(id).arg(utf8Text(project.error().message)));
          return;
        }
        emit projectRestored(*project, id);
      });
}

namespace {
// The run's latest measurement, or an error that says how to import one.
Result<storage::MeasurementRecord> latestMeasurement(storage::ExperimentLog& log,
                                                     std::int64_t run_id) {
  auto m = log.loadLatestMeasurement(run_id);
  if (!m) return tl::unexpected(m.error());
  if (!*m) {
    return fail(ErrorCode::kInvalidArgument,
                "run " + std::to_string(run_id) +
                    " has no measurement: import one first (Import Measurement)");
  }
  return std::move(**m);
}
}  // namespace

void ExperimentsPresenter::loadLatestMeasurement(std::int64_t run_id) {
  submit<Result<storage::MeasurementRecord>>(
      [run_id](storage::ExperimentLog& log) -> Result<storage::MeasurementRecord> {
        return latestMeasurement(log, run_id);
      },
      [this, run_id](Result<storage::MeasurementRecord> m) {
        if (!m) {
          emit failed(tr("Run #%1: %2").arg(run_id).arg(utf8Text(m.error().message)));
          return;
        }
        emit measurementLoaded(*m);
      });
}

void ExperimentsPresenter::loadRunWithMeasurement(std::int64_t run_id) {
  using Pair = std::pair<std::shared_ptr<const storage::RunRecord>,
                         std::shared_ptr<const storage::MeasurementRecord>>;
  submit<Result<Pair>>(
      [run_id](storage::ExperimentLog& log) -> Result<Pair> {
        auto run = log.loadRun(run_id, /*with_series=*/true);
        if (!run) return tl::unexpected(run.error());
        auto m = latestMeasurement(log, run_id);
        if (!m) return tl::unexpected(m.error());
        return Pair{std::make_shared<const storage::RunRecord>(std::move(*run)),
                    std::make_shared<const storage::MeasurementRecord>(std::move(*m))};
      },
      [this, run_id](Result<Pair> r) {
        if (!r) {
          emit failed(tr("Run #%1: %2").arg(run_id).arg(utf8Text(r.error().message)));
          return;
        }
        emit runMeasurementLoaded(r->first, r->second);
      });
}

void ExperimentsPresenter::modifyAndRefresh(
    std::function<Result<void>(storage::ExperimentLog&)> change) {
  submit<Result<void>>(std::move(change), [this](Result<void> done) {
    if (!done) emit failed(utf8Text(done.error().message));
    refresh();
  });
}

void ExperimentsPresenter::setNotes(std::int64_t id, const QString& notes) {
  modifyAndRefresh(
      [id, n = notes.toStdString()](storage::ExperimentLog& log) { return log.setNotes(id, n); });
}

void ExperimentsPresenter::setTags(std::int64_t id, const QStringList& tags) {
  std::vector<std::string> t;
  for (const QString& tag : tags) {
    if (!tag.trimmed().isEmpty()) t.push_back(tag.trimmed().toStdString());
  }
  modifyAndRefresh([id, t](storage::ExperimentLog& log) { return log.setTags(id, t); });
}

void ExperimentsPresenter::trashRuns(const std::vector<std::int64_t>& ids) {
  modifyAndRefresh([ids](storage::ExperimentLog& log) -> Result<void> {
    for (std::int64_t id : ids) {
      if (auto r = log.trashRun(id); !r) return r;
    }
    return {};
  });
}

void ExperimentsPresenter::restoreRuns(const std::vector<std::int64_t>& ids) {
  modifyAndRefresh([ids](storage::ExperimentLog& log) -> Result<void> {
    for (std::int64_t id : ids) {
      if (auto r = log.restoreRun(id); !r) return r;
    }
    return {};
  });
}

void ExperimentsPresenter::emptyTrash() {
  submit<Result<std::int64_t>>(
      [](storage::ExperimentLog& log) { return log.emptyTrash(); },
      [this](Result<std::int64_t> n) {
        if (!n) {
          emit failed(utf8Text(n.error().message));
        } else {
          emit info(tr("%n run(s) deleted for good", nullptr, static_cast<int>(*n)));
        }
        refresh();
      });
}

QString ExperimentsPresenter::importFindings(const io::LogTable& table,
                                             const storage::ChannelMap& map) {
  constexpr std::size_t kShown = 3;
  auto check = storage::checkMappedColumns(table, map, kShown);
  if (!check) return QString::fromStdString(check.error().message);
  if (check->ok()) return {};
  QStringList lines{tr("The import would refuse this mapping: %n problem(s), e.g.", nullptr,
                       static_cast<int>(check->total))};
  for (const auto& f : check->findings) lines << QString::fromStdString(f.message);
  return lines.join(QLatin1Char('\n'));
}

Result<io::LogTable> ExperimentsPresenter::previewLog(const QString& file) {
  return io::readLog(file.toStdString());
}

void ExperimentsPresenter::importMeasurement(std::int64_t run_id, const QString& file,
                                             const storage::ChannelMap& map) {
  submit<Result<std::int64_t>>(
      [run_id, path = file.toStdString(),
       map](storage::ExperimentLog& log) -> Result<std::int64_t> {
        auto read = storage::readMeasuredLog(path);  // the same caps and messages as `log import`
        if (!read) return tl::unexpected(read.error());
        auto m = storage::measurementOf(run_id, *read, map);
        if (!m) return tl::unexpected(m.error());
        return log.addMeasurement(*m);
      },
      [this, run_id](Result<std::int64_t> id) {
        if (!id) {
          emit failed(tr("Nothing was imported: %1").arg(utf8Text(id.error().message)));
          return;
        }
        emit measurementImported(run_id, *id);
        emit info(tr("Measurement #%1 imported onto run #%2").arg(*id).arg(run_id));
        refresh();
        overlayRuns({run_id});
      });
}

void ExperimentsPresenter::overlayRuns(const std::vector<std::int64_t>& ids) {
  submit<Result<OverlayBundle>>(
      [ids](storage::ExperimentLog& log) { return loadOverlays(log, ids); },
      [this](Result<OverlayBundle> bundle) {
        if (!bundle) {
          emit failed(tr("Cannot overlay: %1").arg(utf8Text(bundle.error().message)));
          return;
        }
        overlays_ = std::move(bundle->overlays);
        comparison_ = std::move(bundle->comparison);
        emit overlaysChanged();
      });
}

void ExperimentsPresenter::clearOverlays() {
  overlays_.clear();
  comparison_.clear();
  emit overlaysChanged();
}

std::optional<std::int64_t> ExperimentsPresenter::savedRunId(const RunOutcome& run) const {
  const void* key = run.belt  ? static_cast<const void*>(run.belt.get())
                    : run.arm ? static_cast<const void*>(run.arm.get())
                              : static_cast<const void*>(run.multi.get());
  if (key != nullptr && key == saved_run_.get()) return saved_run_id_;
  return std::nullopt;
}

void ExperimentsPresenter::recordExport(const RunOutcome& run,
                                        const storage::ExportRecord& record) {
  if (!log_) return;  // exporting never needs the log
  storage::ExportRecord r = record;
  r.run_id = savedRunId(run);
  submit<Result<std::int64_t>>(
      [r](storage::ExperimentLog& log) { return log.recordExport(r); },
      [this](Result<std::int64_t> id) {
        if (!id) {
          emit failed(
              tr("The export was written but not recorded: %1").arg(utf8Text(id.error().message)));
          return;
        }
        emit exportRecorded(*id);
      });
}

void ExperimentsPresenter::backup(const QString& destination) {
  submit<Result<void>>(
      [dest = destination.toStdString()](storage::ExperimentLog& log) -> Result<void> {
        if (auto r = log.backup(dest); !r) return r;
        auto recorded = log.recordExport({.what = "backup", .destination = dest});
        if (!recorded) return tl::unexpected(recorded.error());
        return {};
      },
      [this, destination](Result<void> done) {
        if (!done) {
          emit failed(tr("Backup failed: %1").arg(utf8Text(done.error().message)));
          return;
        }
        emit info(tr("Copy of the experiment log saved to %1")
                      .arg(QDir::toNativeSeparators(destination)));
      });
}

void ExperimentsPresenter::check() {
  submit<Result<storage::CheckReport>>(
      [](storage::ExperimentLog& log) { return log.check(); },
      [this](Result<storage::CheckReport> report) {
        if (!report) {
          emit failed(tr("The check could not run: %1").arg(utf8Text(report.error().message)));
        } else if (report->ok) {
          emit info(tr("Experiment log is intact: integrity ok, %1 series checksums verified")
                        .arg(report->series_checked));
        } else {
          emit failed(tr("The experiment log is damaged: %1")
                          .arg(utf8Text(storage::toJson(*report).dump(1))));
        }
      });
}

}  // namespace flexteach::ui
