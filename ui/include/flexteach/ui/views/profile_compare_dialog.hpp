#pragma once
// Run → Compare Trapezoid / S-curve…: the S-curve's jerk limit (automatic, or entered in
// rad/s³) and the settling tolerance, Compare, then the comparison table and plots of
// ComparisonDialog, and the actions Use S-curve (sets the project's j_max) and Save to Log.
// Passive: the presenter runs the comparison and holds the result that this dialog shows.

#include "flexteach/pipeline/compare_profiles.hpp"
#include "flexteach/ui/views/comparison_dialog.hpp"

class QCheckBox;

namespace flexteach::ui {

class NumberSpinBox;
class ProfileComparePresenter;

class ProfileCompareDialog : public ComparisonDialog {
  Q_OBJECT
 public:
  ProfileCompareDialog(ProfileComparePresenter* presenter, QWidget* parent = nullptr);

  [[nodiscard]] pipeline::ProfileComparisonParams params() const;  // the settings on screen
  [[nodiscard]] QPushButton* compareButton() const { return compare_; }
  [[nodiscard]] QPushButton* applyButton() const { return apply_; }
  [[nodiscard]] QPushButton* saveButton() const { return save_; }
  [[nodiscard]] QCheckBox* automaticJerk() const { return auto_jerk_; }
  [[nodiscard]] NumberSpinBox* jerkField() const { return j_max_; }

 signals:
  void saveRequested();

 private:
  void showResult();

  ProfileComparePresenter* presenter_;
  QCheckBox* auto_jerk_;
  NumberSpinBox *j_max_, *tolerance_;
  QPushButton *compare_, *apply_, *save_;
};

}  // namespace flexteach::ui
