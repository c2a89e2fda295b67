#pragma once
// State of the batch studies (Run → Tune γ…, Run → Robustness…): runs pipeline::tuneGamma or
// pipeline::robustness on a snapshot of the project off the GUI thread (both cores, progress
// reported, cancellable), drops a result whose project has changed since (stale), keeps the
// latest result and what the dialogs show of it, applies the recommended γ to the project (an
// undoable edit) and stores a study in the experiment log.

#include <optional>
#include <string>

#include <QObject>
#include <QString>

#include "flexteach/pipeline/robustness.hpp"
#include "flexteach/pipeline/tune_gamma.hpp"
#include "flexteach/storage/records.hpp"
#include "flexteach/ui/presenters/background_job.hpp"

namespace flexteach::ui {

class ProjectDocument;

// Significant digits of the recommended γ that the Tune dialog shows ("Use γ = 304.9 rad/s")
// and that applyRecommendedGamma sets: what is shown is what is set.
inline constexpr int kShownGammaDigits = 4;

class StudyPresenter : public QObject {
  Q_OBJECT
 public:
  explicit StudyPresenter(ProjectDocument* document, QObject* parent = nullptr);

  // Starts a study on the project as it is now (cancelling one that runs). Belt projects, and
  // the selected belt axis of a multi-axis project (synchronised, as the multi run runs it):
  // failed() otherwise.
  void runTune(const pipeline::TuneParams& params);
  void runRobustness(const pipeline::RobustnessParams& params);
  void cancel();
  [[nodiscard]] bool isBusy() const { return job_.isBusy(); }

  [[nodiscard]] const std::optional<pipeline::TuneResult>& tuneResult() const { return tune_; }
  // The recommended γ as shown and applied: kShownGammaDigits, rounded towards zero (never
  // above the recommendation). nullopt without a recommendation.
  [[nodiscard]] std::optional<double> gammaToApply() const;
  // The largest a_max and v_max that fit at the recommended γ (computed with the tune study).
  [[nodiscard]] const std::optional<pipeline::MaxLimitsResult>& maxLimits() const {
    return max_limits_;
  }
  [[nodiscard]] const std::optional<pipeline::RobustnessResult>& robustnessResult() const {
    return robustness_;
  }

  // Sets compensation.gamma to the recommendation (one undo step); false when there is none or
  // the project has changed kind since.
  bool applyRecommendedGamma();
  // The project a study runs on: the belt project, or the selected belt axis of a multi-axis
  // project synchronised as the multi run runs it; an error message otherwise.
  [[nodiscard]] Result<io::Project> studyProject() const;
  // The project's γ now [rad/s] (belt projects; nullopt otherwise): the Tune plot's markers
  // compare it with the γ the study started from.
  [[nodiscard]] std::optional<double> projectGamma() const;
  // The latest result of each kind as an experiment-log record (kind "tune" / "robustness").
  [[nodiscard]] std::optional<storage::RunRecord> tuneRecord() const;
  [[nodiscard]] std::optional<storage::RunRecord> robustnessRecord() const;

 signals:
  void busyChanged(bool busy);
  void progress(int done, int total);
  void tuneFinished();         // tuneResult() holds the new result
  void projectGammaChanged();  // compensation.gamma was edited, applied, undone or redone
  void robustnessFinished();   // robustnessResult() holds the new result
  void failed(const QString& message);
  void cancelled();

 private:
  [[nodiscard]] bool hasField(const std::string& key) const;
  template <typename T, typename Work, typename Done>
  void start(Work work, Done done);

  ProjectDocument* document_;
  BackgroundJob job_;
  io::Project tune_project_, robustness_project_;  // what each result was computed on
  std::string pending_gamma_key_;                  // the γ field of the running study
  std::string study_gamma_key_;  // the γ field of the tune result (an axis' of a multi)
  std::optional<pipeline::TuneResult> tune_;
  std::optional<pipeline::MaxLimitsResult> max_limits_;
  std::optional<pipeline::RobustnessResult> robustness_;
};

}  // namespace flexteach::ui
