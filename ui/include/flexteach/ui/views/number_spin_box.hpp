#pragma once
// A spin box for physical values of any magnitude: shows the shortest exact form ("1.5e-5"),
// accepts scientific notation, steps by 1 % of the value (or a fixed step), and accepts values
// the core will reject (negative inertia, …) so that the core's message can be shown.

#include <QDoubleSpinBox>

namespace flexteach::ui {

class NumberSpinBox : public QDoubleSpinBox {
  Q_OBJECT
 public:
  explicit NumberSpinBox(QWidget* parent = nullptr);
  void setFixedStep(double step) { fixed_step_ = step; }
  void setZeroStep(double step) { zero_step_ = step; }

  QString textFromValue(double value) const override;
  double valueFromText(const QString& text) const override;
  QValidator::State validate(QString& input, int& pos) const override;
  void fixup(QString& input) const override;
  void stepBy(int steps) override;
  QSize sizeHint() const override;
  QSize minimumSizeHint() const override;

 protected:
  StepEnabled stepEnabled() const override { return StepUpEnabled | StepDownEnabled; }

 private:
  double fixed_step_ = 0.0;
  double zero_step_ = 1e-3;
};

}  // namespace flexteach::ui
