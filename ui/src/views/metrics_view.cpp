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
  tree_->header()->setSectionResizeMode(1, QHeaderView::ResizeToContents);
  tree_->header()->setSectionResizeMode(2, QHeaderView::ResizeToContents);
  layout->addWidget(tree_, 1);
}

void MetricsView::setReport(const MetricsReport& report) {
  report_ = report;
  problem_->hide();
  tree_->setEnabled(true);
  tree_->clear();
  QTreeWidgetItem* section = nullptr;
  const QIcon warn = style()->standardIcon(QStyle::SP_MessageBoxWarning);
  const QIcon error = style()->standardIcon(QStyle::SP_MessageBoxCritical);
  const QIcon good = style()->standardIcon(QStyle::SP_DialogApplyButton);
  for (const MetricRow& r : report.rows) {
    if (!section || section->text(0) != r.section) {
      section = new QTreeWidgetItem(tree_, {r.section});
      QFont f = section->font(0);
      f.setBold(true);
      section->setFont(0, f);
      section->setFirstColumnSpanned(true);
      section->setExpanded(true);
    }
    auto* item = new QTreeWidgetItem(
        section, {r.name, r.value, r.unit == QStringLiteral("1") ? QString() : r.unit});
    item->setTextAlignment(1, Qt::AlignRight | Qt::AlignVCenter);
    if (!r.tooltip.isEmpty()) {
      for (int c = 0; c < 3; ++c) item->setToolTip(c, r.tooltip);
    }
    if (r.severity == Severity::kWarning) {
      item->setIcon(0, warn);
      if (r.section == tr("Warnings")) {
        item->setFirstColumnSpanned(false);
        item->setText(0, r.value);
        item->setText(1, QString());
        item->setToolTip(0, r.name + QStringLiteral(": ") + r.value);
      }
      if (section) section->setIcon(0, warn);
    } else if (r.severity == Severity::kError) {
      item->setIcon(0, error);
    } else if (r.severity == Severity::kGood && r.section == tr("Warnings")) {
      item->setIcon(0, good);
    }
  }
}

void MetricsView::setProblem(const QString& message) {
  problem_->setText(QStringLiteral("⚠ ") + message +
                    (report_.rows.empty() ? QString() : tr("\nShowing the last valid run.")));
  problem_->setVisible(!message.isEmpty());
}

}  // namespace flexteach::ui
