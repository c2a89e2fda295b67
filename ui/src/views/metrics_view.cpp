#include "flexteach/ui/views/metrics_view.hpp"

#include <QHeaderView>
#include <QLabel>
#include <QStyle>
#include <QToolButton>
#include <QTreeWidget>
#include <QVBoxLayout>

namespace flexteach::ui {

MetricsView::MetricsView(QWidget* parent) : QWidget(parent) {
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(2, 2, 2, 2);
  layout->setSpacing(2);
  auto* bar = new QHBoxLayout;
  problem_ = new QLabel(this);
  problem_->setObjectName(QStringLiteral("metricsProblem"));
  problem_->setWordWrap(true);
  problem_->setStyleSheet(QStringLiteral("color: #d32f2f;"));
  problem_->hide();
  auto* copy = new QToolButton(this);
  copy->setText(tr("Copy"));
  copy->setToolTip(tr("Copy the metrics as text"));
  copy->setAutoRaise(true);
  connect(copy, &QToolButton::clicked, this, &MetricsView::copyRequested);
  bar->addWidget(problem_, 1);
  bar->addWidget(copy, 0, Qt::AlignRight | Qt::AlignTop);
  layout->addLayout(bar);
  tree_ = new QTreeWidget(this);
  tree_->setColumnCount(3);
  tree_->setHeaderLabels({tr("Quantity"), tr("Value"), tr("Unit")});
  tree_->setRootIsDecorated(true);
  tree_->setUniformRowHeights(true);
  tree_->setAlternatingRowColors(true);
  tree_->header()->setStretchLastSection(false);
  tree_->header()->setSectionResizeMode(0, QHeaderView::Stretch);
  // Sized once per report (fitColumns), not ResizeToContents: that re-measures every row on
  // each changed cell, most of an edit's frame with the paper's ~40 rows.
  tree_->header()->setSectionResizeMode(1, QHeaderView::Interactive);
  tree_->header()->setSectionResizeMode(2, QHeaderView::Interactive);
  layout->addWidget(tree_, 1);
}

namespace {

bool sameRows(const MetricsReport& a, const MetricsReport& b) {
  if (a.rows.size() != b.rows.size()) return false;
  for (std::size_t i = 0; i < a.rows.size(); ++i) {
    const MetricRow& r = a.rows[i];
    const MetricRow& q = b.rows[i];
    if (r.section != q.section || r.name != q.name || r.unit != q.unit ||
        r.severity != q.severity) {
      return false;
    }
  }
  return true;
}

// A warning row shows its text in the first column; other rows name, value, unit.
void fillItem(QTreeWidgetItem* item, const MetricRow& r, bool warning_text) {
  const QString name = warning_text ? r.value : r.name;
  const QString value = warning_text ? QString() : r.value;
  if (item->text(0) != name) item->setText(0, name);
  if (item->text(1) != value) item->setText(1, value);
  const QString unit = r.unit == QStringLiteral("1") ? QString() : r.unit;
  if (item->text(2) != unit) item->setText(2, unit);
  for (int c = 0; c < 3; ++c) {
    const QString tip =
        warning_text && c == 0 ? r.name + QStringLiteral(": ") + r.value : r.tooltip;
    if (item->toolTip(c) != tip) item->setToolTip(c, tip);
  }
}

}  // namespace

void MetricsView::setReport(const MetricsReport& report) {
  const bool in_place = !items_.empty() && sameRows(report, report_);
  report_ = report;
  problem_->hide();
  tree_->setEnabled(true);
  if (in_place) {
    for (std::size_t i = 0; i < report_.rows.size(); ++i) {
      const MetricRow& r = report_.rows[i];
      fillItem(items_[i], r, r.severity == Severity::kWarning && r.section == tr("Warnings"));
    }
  } else {
    rebuild();
  }
  tree_->resizeColumnToContents(1);
  tree_->resizeColumnToContents(2);
}

void MetricsView::rebuild() {
  tree_->clear();
  items_.clear();
  QTreeWidgetItem* section = nullptr;
  const QIcon warn = style()->standardIcon(QStyle::SP_MessageBoxWarning);
  const QIcon error = style()->standardIcon(QStyle::SP_MessageBoxCritical);
  const QIcon good = style()->standardIcon(QStyle::SP_DialogApplyButton);
  for (const MetricRow& r : report_.rows) {
    if (!section || section->text(0) != r.section) {
      section = new QTreeWidgetItem(tree_, {r.section});
      QFont f = section->font(0);
      f.setBold(true);
      section->setFont(0, f);
      section->setFirstColumnSpanned(true);
      section->setExpanded(true);
    }
    auto* item = new QTreeWidgetItem(section);
    item->setTextAlignment(1, Qt::AlignRight | Qt::AlignVCenter);
    const bool warning_text = r.severity == Severity::kWarning && r.section == tr("Warnings");
    fillItem(item, r, warning_text);
    if (r.severity == Severity::kWarning) {
      item->setIcon(0, warn);
      if (section) section->setIcon(0, warn);
    } else if (r.severity == Severity::kError) {
      item->setIcon(0, error);
    } else if (r.severity == Severity::kGood && r.section == tr("Warnings")) {
      item->setIcon(0, good);
    }
    items_.push_back(item);
  }
}

void MetricsView::setProblem(const QString& message) {
  problem_->setText(QStringLiteral("⚠ ") + message +
                    (report_.rows.empty() ? QString() : tr("\nShowing the last valid run.")));
  problem_->setVisible(!message.isEmpty());
}

}  // namespace flexteach::ui
