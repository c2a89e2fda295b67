#pragma once
// State of Run → Identify Model…: the measured log (read and its columns guessed here), the
// fit (pipeline::identifyModel on a snapshot of the project, off the GUI thread, cancellable, a
// result of a superseded fit dropped), the latest result and applying it to the open project as
// one undo step.

#include <atomic>
#include <memory>
#include <optional>
#include <vector>

#include <QObject>
#include <QString>
#include <QStringList>

#include "flexteach/io/log_import.hpp"
#include "flexteach/pipeline/identify_model.hpp"
#include "flexteach/storage/records.hpp"
#include "flexteach/ui/presenters/background_job.hpp"

namespace flexteach::ui {

class ProjectDocument;

class IdentifyPresenter : public QObject {
  Q_OBJECT
 public:
  explicit IdentifyPresenter(ProjectDocument* document, QObject* parent = nullptr);

  // Reads and parses the log; on success its columns and the guessed mapping are available and
  // logLoaded() is emitted, else failed(message) and false.
  bool loadLog(const QString& path);
  // A measurement of the experiment log as the log to fit (its series t, motor_pos, load_pos in
  // SI as `log import` stored them; no input column, so the input is the open project's taught
  // data): logLoaded(), or failed(message) and false when it has no t or no channel.
  bool loadMeasurement(const storage::MeasurementRecord& measurement);
  [[nodiscard]] bool hasLog() const { return table_.has_value(); }
  [[nodiscard]] const QString& logPath() const { return path_; }
  // "name [unit]" per column, in order.
  [[nodiscard]] QStringList columnLabels() const;
  [[nodiscard]] const pipeline::IdentifyColumns& guessedColumns() const { return guess_; }

  // Starts a fit on the project as it is now (cancelling one that runs). Belt projects only.
  void run(const pipeline::IdentifyColumns& columns,
           const std::vector<identification::BeltParam>& free);
  void cancel();
  [[nodiscard]] bool isBusy() const { return job_.isBusy(); }
  [[nodiscard]] const std::optional<pipeline::ModelIdentification>& result() const {
    return result_;
  }
  // Sets the identified drive parameters on the open project (one undo step); false without a
  // result or when the project is not a belt project any more.
  bool applyIdentified();

 signals:
  void logLoaded();
  void busyChanged(bool busy);
  void finished();  // result() holds the new result
  void failed(const QString& message);
  void cancelled();

 private:
  ProjectDocument* document_;
  std::optional<io::LogTable> table_;
  QString path_;
  QString source_name_;  // names the log in the result: the file name, or the measurement
  pipeline::IdentifyColumns guess_;
  BackgroundJob job_;
  std::optional<pipeline::ModelIdentification> result_;
};

}  // namespace flexteach::ui
