#pragma once
// Experiments → Frequency Response of Selected Run: the measured FRF as a Bode plot (magnitude,
// phase, coherence over a log frequency axis) with the project's model and the fitted model
// overlaid, resonance and anti-resonance marked, the table of fitted parameters and modal
// figures with their 95 % intervals, the free parameters and Fit, and "Use Fitted Model".
// Passive: the FrfPresenter estimates, fits and applies.

#include <vector>

#include <QDialog>

#include "flexteach/identification/identify_belt.hpp"

class QCheckBox;
class QLabel;
class QProgressBar;
class QPushButton;
class QTableWidget;

namespace flexteach::ui {

class FrfPresenter;
class PlotPanel;

class FrfDialog : public QDialog {
  Q_OBJECT
 public:
  explicit FrfDialog(FrfPresenter* presenter, QWidget* parent = nullptr);

  [[nodiscard]] std::vector<identification::BeltParam> freeParams() const;
  [[nodiscard]] QCheckBox* freeBox(identification::BeltParam p) const {
    return free_[static_cast<int>(p)];
  }
  [[nodiscard]] QPushButton* fitButton() const { return fit_; }
  [[nodiscard]] QPushButton* applyButton() const { return apply_; }
  [[nodiscard]] QTableWidget* table() const { return table_; }
  [[nodiscard]] PlotPanel* plot() const { return plot_; }
  [[nodiscard]] QString summaryText() const;

 private:
  void showResult();
  void setBusy(bool busy);

  FrfPresenter* presenter_;
  QLabel* source_ = nullptr;
  QCheckBox* free_[identification::kBeltParamCount] = {};
  QPushButton *fit_ = nullptr, *cancel_ = nullptr, *apply_ = nullptr;
  QProgressBar* progress_ = nullptr;
  QTableWidget* table_ = nullptr;
  PlotPanel* plot_ = nullptr;
  QLabel* summary_ = nullptr;
};

}  // namespace flexteach::ui
