#pragma once
// A spin box for physical values of any magnitude: shows the shortest exact form ("1.5e-5"),
// accepts scientific notation, steps by 1 % of the value (or a fixed step), and accepts values
// the core will reject (negative inertia, …) so that the core's message can be shown. Text
// that is no finite number ("1e400", "1.2.3") is refused visibly on Enter or focus-out (a tooltip
// at the field and inputRejected), never silently replaced by the old value. The mouse wheel
// changes the value only when the field has focus; otherwise it scrolls the panel.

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
  // The message of the last refused text (empty when none since the last accepted edit).
  [[nodiscard]] const QString& rejection() const { return rejection_; }

 signals:
  void inputRejected(const QString& message);

 protected:
  StepEnabled stepEnabled() const override { return StepUpEnabled | StepDownEnabled; }
  void keyPressEvent(QKeyEvent* event) override;
  void focusOutEvent(QFocusEvent* event) override;
  void wheelEvent(QWheelEvent* event) override;

 private:
  double fixed_step_ = 0.0;
  void checkText();  // before the base class commits or restores the typed text
  double zero_step_ = 1e-3;
  QString rejection_;
};

}  // namespace flexteach::ui
