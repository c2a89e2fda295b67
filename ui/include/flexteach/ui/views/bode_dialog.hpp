#pragma once
// View → Bode: the model's Bode plot (magnitude, phase over a log frequency axis, resonance and
// anti-resonance marked) and a line with the modal figures. Passive: the BodePresenter computes,
// the dialog shows what it holds.

#include <QDialog>

class QLabel;

namespace flexteach::ui {

class BodePresenter;
class PlotPanel;

class BodeDialog : public QDialog {
  Q_OBJECT
 public:
  explicit BodeDialog(BodePresenter* presenter, QWidget* parent = nullptr);

  [[nodiscard]] PlotPanel* plot() const { return plot_; }
  [[nodiscard]] QString summaryText() const;

 private:
  void showResult();

  BodePresenter* presenter_;
  PlotPanel* plot_;
  QLabel* summary_;
};

}  // namespace flexteach::ui
