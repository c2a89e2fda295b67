#include "flexteach/ui/views/comparison_dialog.hpp"

#include <QApplication>
#include <QClipboard>
#include <QDialogButtonBox>
#include <QHeaderView>
#include <QLabel>
#include <QPushButton>
#include <QTableWidget>
#include <QVBoxLayout>

#include "flexteach/ui/plot/plot_panel.hpp"

namespace flexteach::ui {

ComparisonDialog::ComparisonDialog(const QString& object_name, const QString& plot_name,
                                   QWidget* parent)
    : QDialog(parent),
      layout_(new QVBoxLayout(this)),
      title_(new QLabel(this)),
      note_(new QLabel(this)),
      status_(new QLabel(this)),
      table_(new QTableWidget(this)),
      plot_(new PlotPanel(this)),
      buttons_(new QDialogButtonBox(QDialogButtonBox::Close, this)) {
  setObjectName(object_name);
  plot_->setObjectName(plot_name);
  title_->setWordWrap(true);
  note_->setWordWrap(true);
  status_->setObjectName(QStringLiteral("comparisonStatus"));
  table_->setEditTriggers(QAbstractItemView::NoEditTriggers);
  table_->verticalHeader()->hide();
  QPushButton* copy = buttons_->addButton(tr("Copy"), QDialogButtonBox::ActionRole);
  connect(copy, &QPushButton::clicked, this,
          [this] { QApplication::clipboard()->setText(tableText()); });
  connect(buttons_, &QDialogButtonBox::rejected, this, &QDialog::close);
  layout_->addWidget(title_);
  layout_->addWidget(table_, 1);
  layout_->addWidget(plot_, 2);
  layout_->addWidget(note_);
  layout_->addWidget(status_);
  layout_->addWidget(buttons_);
  resize(1000, 760);
}

void ComparisonDialog::setSettings(QWidget* settings) {
  settings->setParent(this);
  layout_->insertWidget(0, settings);
}

void ComparisonDialog::showTable(const ComparisonTable& t) {
  shown_ = t;
  title_->setText(t.title);
  note_->setText(t.note);
  table_->clear();
  table_->setRowCount(static_cast<int>(t.rows.size()));
  table_->setColumnCount(static_cast<int>(t.headers.size()));
  table_->setHorizontalHeaderLabels(t.headers);
  for (int r = 0; r < table_->rowCount(); ++r) {
    const QStringList& row = t.rows[static_cast<std::size_t>(r)];
    for (int c = 0; c < table_->columnCount() && c < row.size(); ++c) {
      auto* item = new QTableWidgetItem(row[c]);
      if (c > 0) item->setTextAlignment(Qt::AlignRight | Qt::AlignVCenter);
      table_->setItem(r, c, item);
    }
  }
  table_->resizeColumnsToContents();
}

void ComparisonDialog::showPlot(PlotSpec spec) { plot_->setSpec(std::move(spec)); }

void ComparisonDialog::setStatus(const QString& text) { status_->setText(text); }

QString ComparisonDialog::status() const { return status_->text(); }

QPushButton* ComparisonDialog::addAction(const QString& text) {
  return buttons_->addButton(text, QDialogButtonBox::ActionRole);
}

}  // namespace flexteach::ui
