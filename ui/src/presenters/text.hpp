#pragma once
// Text of numbers and strings for the UI's tables and labels: one definition, so every view
// shows a value the same way (and unity builds see one helper, not a copy per file).

#include <QString>
#include <QVector>
#include <string_view>
#include <vector>

#include "flexteach/common/validate.hpp"

namespace flexteach::ui {

// formatNumber's shortest text that reads back as the same double ("1.5e-05", "130").
inline QString numberText(double x) { return QString::fromStdString(formatNumber(x)); }

// x to `digits` significant digits ("0.1235"), for compact tables.
inline QString shortNumber(double x, int digits = 4) { return QString::number(x, 'g', digits); }

inline QString utf8Text(std::string_view s) {
  return QString::fromUtf8(s.data(), static_cast<qsizetype>(s.size()));
}

template <typename Range>
QVector<double> toQVector(const Range& v) {
  return QVector<double>(v.begin(), v.end());
}

}  // namespace flexteach::ui
