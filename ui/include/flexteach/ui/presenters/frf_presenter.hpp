#pragma once
// State of Experiments → Frequency Response of Selected Run: the excitation run and its
// measurement (read from the experiment log by the ExperimentsPresenter), the analysis
// (pipeline::frfOfMeasurement, then identification::fitFrf through pipeline::
// frfDataFromEstimate, started from the open project's drive) off the GUI thread, cancellable,
// a superseded result dropped, and Use Fitted Model as one undo step.

#include <memory>
#include <optional>
#include <vector>

#include <QObject>
#include <QString>

#include "flexteach/storage/records.hpp"
#include "flexteach/ui/presenters/background_job.hpp"
#include "flexteach/ui/presenters/frf_view_model.hpp"

namespace flexteach::ui {

class ProjectDocument;

class FrfPresenter : public QObject {
  Q_OBJECT
 public:
  explicit FrfPresenter(ProjectDocument* document, QObject* parent = nullptr);

  // The run (with its series) and its measurement; starts the analysis.
  void setSource(std::shared_ptr<const storage::RunRecord> run,
                 std::shared_ptr<const storage::MeasurementRecord> measurement);
  [[nodiscard]] bool hasSource() const { return run_ && measurement_; }
  [[nodiscard]] QString sourceText() const;

  // Estimates and fits again with these free parameters (default J_M, J_L, K_L, D_L).
  void run(const std::vector<identification::BeltParam>& free);
  void cancel();
  [[nodiscard]] bool isBusy() const { return job_.isBusy(); }
  [[nodiscard]] const std::shared_ptr<const FrfAnalysis>& result() const { return result_; }

  // Sets the fitted drive parameters on the open project (one undo step); false without a fit
  // or when the project is not a belt project.
  bool applyFitted();

 signals:
  void busyChanged(bool busy);
  void finished();
  void failed(const QString& message);
  void cancelled();

 private:
  ProjectDocument* document_;
  std::shared_ptr<const storage::RunRecord> run_;
  std::shared_ptr<const storage::MeasurementRecord> measurement_;
  BackgroundJob job_;
  std::shared_ptr<const FrfAnalysis> result_;
};

}  // namespace flexteach::ui
