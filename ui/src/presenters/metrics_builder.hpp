#pragma once
// Internal: appends rows to a MetricsReport section by section (the belt and multi-axis
// reports).

#include "flexteach/ui/presenters/belt_view_model.hpp"

namespace flexteach::ui::detail {

class Builder {
 public:
  explicit Builder(MetricsReport& r) : r_(r) {}
  void section(QString s) { section_ = std::move(s); }
  void add(QString name, QString value, QString unit, QString tip = {},
           Severity sev = Severity::kInfo) {
    r_.rows.push_back(
        {section_, std::move(name), std::move(value), std::move(unit), std::move(tip), sev});
  }
  void num(QString name, double v, QString unit, QString tip = {}, Severity sev = Severity::kInfo) {
    add(std::move(name), formatQuantity(v), std::move(unit), std::move(tip), sev);
  }

 private:
  MetricsReport& r_;
  QString section_;
};

}  // namespace flexteach::ui::detail
