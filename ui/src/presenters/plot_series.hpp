#pragma once
// What the belt and arm plot specs build their series from: a legend group (id, label, style)
// and a series of that group from core samples.

#include <Eigen/Core>
#include <QString>
#include <QVector>

#include "flexteach/ui/plot/plot_spec.hpp"

namespace flexteach::ui::plot_series {

inline QVector<double> toQVector(const Eigen::VectorXd& v) {
  return QVector<double>(v.data(), v.data() + v.size());
}

struct Group {
  const char* id;
  const char* label;
  SeriesStyle style;
};

inline PlotSeries series(const Group& g, QString id, QString name, const QVector<double>& t,
                         const Eigen::VectorXd& y) {
  return PlotSeries{std::move(id), QString::fromLatin1(g.id), std::move(name), t, toQVector(y),
                    g.style};
}

// An empty panel: id (Latin-1), full and short y labels with their units (UTF-8), readout unit.
inline PlotPanelSpec panel(const char* id, const QString& label, const char* y_short,
                           const char* unit) {
  PlotPanelSpec p;
  p.id = QString::fromLatin1(id);
  p.y_label = label;
  p.y_short = QString::fromUtf8(y_short);
  p.unit = QString::fromUtf8(unit);
  return p;
}

}  // namespace flexteach::ui::plot_series
