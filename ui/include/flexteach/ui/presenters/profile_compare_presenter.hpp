#pragma once
// State of Run → Compare Trapezoid / S-curve…: runs pipeline::compareProfiles on a snapshot of
// the project off the GUI thread, drops a result that a newer request has replaced, keeps the
// latest result, its table and plot, applies the S-curve's j_max to the project (one undo step)
// and turns the comparison into an experiment-log record (kind "profiles").

#include <atomic>
#include <memory>
#include <optional>

#include <QObject>
#include <QString>

#include "flexteach/pipeline/compare_profiles.hpp"
#include "flexteach/storage/records.hpp"
#include "flexteach/ui/presenters/background_job.hpp"

namespace flexteach::ui {

class ProjectDocument;

class ProfileComparePresenter : public QObject {
  Q_OBJECT
 public:
  explicit ProfileComparePresenter(ProjectDocument* document, QObject* parent = nullptr);

  // Compares on the project as it is now (a running comparison is cancelled). Belt projects
  // only: failed() otherwise.
  void run(const pipeline::ProfileComparisonParams& params);
  [[nodiscard]] bool isBusy() const { return job_.isBusy(); }
  [[nodiscard]] const std::optional<pipeline::ProfileComparison>& result() const { return result_; }
  // Sets motion.j_max to the compared S-curve's (one undo step); false without a result or when
  // the project is no longer a belt project.
  bool applySCurve();
  [[nodiscard]] std::optional<storage::RunRecord> record() const;

 signals:
  void busyChanged(bool busy);
  void finished();  // result() holds the new comparison
  void failed(const QString& message);

 private:
  ProjectDocument* document_;
  BackgroundJob job_;
  io::Project project_;  // what result_ was computed on
  std::optional<pipeline::ProfileComparison> result_;
};

}  // namespace flexteach::ui
