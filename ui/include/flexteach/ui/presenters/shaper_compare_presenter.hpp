#pragma once
// State of Run → Compare Input Shapers…: runs pipeline::compareShapers on a snapshot of the
// project off the GUI thread (BackgroundJob: a newer request replaces an older one, whose result
// is dropped), keeps the latest result and the project it was computed on, and turns it into an
// experiment-log record (kind "shapers").

#include <optional>

#include <QObject>
#include <QString>

#include "flexteach/pipeline/compare_shapers.hpp"
#include "flexteach/storage/records.hpp"
#include "flexteach/ui/presenters/background_job.hpp"

namespace flexteach::ui {

class ProjectDocument;

class ShaperComparePresenter : public QObject {
  Q_OBJECT
 public:
  explicit ShaperComparePresenter(ProjectDocument* document, QObject* parent = nullptr);

  // Compares on the project as it is now. Belt projects only: failed() otherwise.
  void run();
  [[nodiscard]] bool isBusy() const { return job_.isBusy(); }
  [[nodiscard]] const std::optional<pipeline::ShaperComparison>& result() const { return result_; }
  [[nodiscard]] std::optional<storage::RunRecord> record() const;

 signals:
  void busyChanged(bool busy);
  void finished();  // result() holds the new comparison
  void failed(const QString& message);

 private:
  ProjectDocument* document_;
  BackgroundJob job_;
  io::Project project_;  // what result_ was computed on
  std::optional<pipeline::ShaperComparison> result_;
};

}  // namespace flexteach::ui
