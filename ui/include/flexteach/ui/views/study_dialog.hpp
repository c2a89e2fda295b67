#pragma once
// The Tune γ and Robustness dialogs: the study's settings, Run / Cancel with a progress bar,
// the plots (the one plot component) and the summary, and the actions on the result (use the
// recommended γ, save the study to the experiment log, copy it as JSON). Passive: the settings
// go to the StudyPresenter, which runs the study; the dialog shows what the presenter holds.

#include <QDialog>

#include "flexteach/pipeline/robustness.hpp"
#include "flexteach/pipeline/tune_gamma.hpp"

class QCheckBox;
class QComboBox;
class QLabel;
class QProgressBar;
class QPushButton;
class QSpinBox;
class QFormLayout;
class QHBoxLayout;

namespace flexteach::ui {

class NumberSpinBox;
class PlotPanel;
class StudyPresenter;

class StudyDialog : public QDialog {
  Q_OBJECT
 public:
  enum class Mode { kTune, kRobustness };
  StudyDialog(Mode mode, StudyPresenter* presenter, QWidget* parent = nullptr);

  [[nodiscard]] Mode mode() const { return mode_; }
  // The settings on screen, as the core takes them (the limits from the project when the
  // dialog opened, then as edited).
  [[nodiscard]] pipeline::TuneParams tuneParams() const;
  [[nodiscard]] pipeline::RobustnessParams robustnessParams() const;
  void setLimits(const trajectory::MotorLimits& limits);  // the project's motor limits

  [[nodiscard]] PlotPanel* plot() const { return plot_; }
  [[nodiscard]] PlotPanel* monteCarloPlot() const { return mc_plot_; }
  [[nodiscard]] QPushButton* runButton() const { return run_; }
  [[nodiscard]] QPushButton* applyButton() const { return apply_; }
  [[nodiscard]] QPushButton* saveButton() const { return save_; }
  [[nodiscard]] QString summaryText() const;
  // Controls, for tests and the controller.
  [[nodiscard]] QComboBox* parameterBox() const { return param_; }
  [[nodiscard]] QSpinBox* monteCarloBox() const { return mc_count_; }
  [[nodiscard]] QSpinBox* pointsBox() const { return points_; }
  [[nodiscard]] NumberSpinBox* torqueLimitField() const { return limit_fields_[2]; }
  [[nodiscard]] QCheckBox* torqueLimitCheck() const { return limit_checks_[2]; }

 signals:
  void saveRequested();  // store the shown study in the experiment log

 private:
  QWidget* buildSettings();
  void createResultWidgets();
  QHBoxLayout* buildButtons();
  void connectControls();
  void buildTuneForm(QFormLayout* form);
  void buildRobustnessForm(QFormLayout* form);
  void startStudy();
  void showResult();
  void setBusy(bool busy);
  void copyJson();

  Mode mode_;
  StudyPresenter* presenter_;
  PlotPanel* plot_ = nullptr;
  PlotPanel* mc_plot_ = nullptr;
  QLabel* summary_ = nullptr;
  QProgressBar* progress_ = nullptr;
  QPushButton *run_ = nullptr, *cancel_ = nullptr, *apply_ = nullptr, *save_ = nullptr,
              *copy_ = nullptr, *close_ = nullptr;
  QSpinBox* points_ = nullptr;
  // Tune.
  NumberSpinBox *tolerance_ = nullptr, *margin_ = nullptr;
  QCheckBox* limit_checks_[5] = {};
  NumberSpinBox* limit_fields_[5] = {};
  // Robustness.
  QComboBox *param_ = nullptr, *param2_ = nullptr;
  NumberSpinBox *low_ = nullptr, *high_ = nullptr, *threshold_ = nullptr, *spread_ = nullptr;
  QSpinBox *mc_count_ = nullptr, *seed_ = nullptr;
};

}  // namespace flexteach::ui
