#pragma once
// A comparison as the GUI shows it (input shapers, trapezoid vs S-curve): a title, column
// headers with units, one row per case, and a note on how to read it.

#include <QString>
#include <QStringList>
#include <vector>

namespace flexteach::ui {

struct ComparisonTable {
  QString title;
  QStringList headers;  // with units
  std::vector<QStringList> rows;
  QString note;
};

// Title, headers and rows, tab-separated, one line each: for the clipboard.
QString comparisonTableText(const ComparisonTable& table);

}  // namespace flexteach::ui
