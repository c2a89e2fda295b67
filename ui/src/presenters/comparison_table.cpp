#include "flexteach/ui/presenters/comparison_table.hpp"

namespace flexteach::ui {

QString comparisonTableText(const ComparisonTable& t) {
  QStringList lines{t.title, t.headers.join(QLatin1Char('\t'))};
  for (const QStringList& r : t.rows) lines << r.join(QLatin1Char('\t'));
  return lines.join(QLatin1Char('\n')) + QLatin1Char('\n');
}

}  // namespace flexteach::ui
