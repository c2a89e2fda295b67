#include "flexteach/ui/views/number_spin_box.hpp"

#include <QFocusEvent>
#include <QKeyEvent>
#include <QLineEdit>
#include <QToolTip>
#include <QWheelEvent>
#include <cfloat>
#include <cmath>

#include "flexteach/ui/params/param_table.hpp"

namespace flexteach::ui {

NumberSpinBox::NumberSpinBox(QWidget* parent) : QDoubleSpinBox(parent) {
  setDecimals(DBL_MAX_10_EXP + DBL_DIG);  // no rounding by the spin box itself
  setRange(-DBL_MAX, DBL_MAX);
  setKeyboardTracking(false);  // typed text commits on Enter or focus out
  setAccelerated(true);
  setCorrectionMode(QAbstractSpinBox::CorrectToPreviousValue);
  setAlignment(Qt::AlignRight);
  setFocusPolicy(Qt::StrongFocus);  // not WheelFocus: a wheel over the dock scrolls it
}

void NumberSpinBox::checkText() {
  QString text = lineEdit()->text();
  int pos = 0;
  if (validate(text, pos) == QValidator::Acceptable || text.trimmed().isEmpty()) {
    rejection_.clear();
    return;
  }
  rejection_ = tr("“%1” is not a finite number (|x| ≤ 1.8e308); the value stays %2")
                   .arg(text.trimmed(), textFromValue(value()));
  QToolTip::showText(mapToGlobal(rect().bottomLeft()), rejection_, this);
  emit inputRejected(rejection_);
}

void NumberSpinBox::keyPressEvent(QKeyEvent* event) {
  if (event->key() == Qt::Key_Return || event->key() == Qt::Key_Enter) checkText();
  QDoubleSpinBox::keyPressEvent(event);
}

void NumberSpinBox::focusOutEvent(QFocusEvent* event) {
  checkText();
  QDoubleSpinBox::focusOutEvent(event);
}

void NumberSpinBox::wheelEvent(QWheelEvent* event) {
  if (!hasFocus()) {
    event->ignore();  // to the scroll area
    return;
  }
  QDoubleSpinBox::wheelEvent(event);
}

QString NumberSpinBox::textFromValue(double value) const { return formatValue(value); }

double NumberSpinBox::valueFromText(const QString& text) const {
  QString t = text.trimmed();
  t.replace(QChar(0x2212), QLatin1Char('-'));
  t.replace(QLatin1Char(','), QLatin1Char('.'));
  bool ok = false;
  const double v = t.toDouble(&ok);
  return ok ? v : value();
}

QValidator::State NumberSpinBox::validate(QString& input, int& /*pos*/) const {
  QString t = input.trimmed();
  t.replace(QChar(0x2212), QLatin1Char('-'));
  t.replace(QLatin1Char(','), QLatin1Char('.'));
  if (t.isEmpty()) return QValidator::Intermediate;
  bool ok = false;
  const double v = t.toDouble(&ok);
  if (ok && std::isfinite(v)) return QValidator::Acceptable;
  for (QChar c : t) {
    if (!(c.isDigit() || c == QLatin1Char('.') || c == QLatin1Char('e') || c == QLatin1Char('E') ||
          c == QLatin1Char('+') || c == QLatin1Char('-'))) {
      return QValidator::Invalid;
    }
  }
  return QValidator::Intermediate;
}

// The range is unlimited, so the base class would size for "-1.797693135e308".
QSize NumberSpinBox::sizeHint() const {
  QSize s = QDoubleSpinBox::sizeHint();
  s.setWidth(fontMetrics().horizontalAdvance(QStringLiteral("-0.0001234567")) + 28);
  return s;
}

QSize NumberSpinBox::minimumSizeHint() const {
  QSize s = QDoubleSpinBox::minimumSizeHint();
  s.setWidth(fontMetrics().horizontalAdvance(QStringLiteral("-1.2345e-5")) + 28);
  return s;
}

void NumberSpinBox::fixup(QString& input) const { input = textFromValue(value()); }

void NumberSpinBox::stepBy(int steps) {
  const double v = value();
  double next;
  if (fixed_step_ > 0) {
    next = v + steps * fixed_step_;
    next = QString::number(next, 'g', 12).toDouble();  // no drift from repeated steps
  } else if (v == 0.0) {
    next = steps * zero_step_;
  } else {
    // 1 % of the value per step, rounded to 3 significant digits so drags land on tidy numbers.
    next = v * std::pow(1.01, steps);
    next = QString::number(next, 'g', 3).toDouble();
    if (next == v) {
      const double scale = std::pow(10.0, std::floor(std::log10(std::abs(v))) - 2);
      next = QString::number(v + (steps > 0 ? scale : -scale), 'g', 3).toDouble();
    }
  }
  setValue(next);
  selectAll();
}

}  // namespace flexteach::ui
