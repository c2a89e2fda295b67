#pragma once
// Parts the dialogs build the same way: a read-only result table, a selectable, wrapping
// summary label of a few lines, the layout and the row that runs the study. One place, so every
// dialog's tables and summaries look and behave alike.
#include <QBoxLayout>
#include <QDialog>
#include <QHeaderView>
#include <QLabel>
#include <QProgressBar>
#include <QPushButton>
#include <QString>
#include <QStringList>
#include <QTableWidget>

namespace flexteach::ui::views {

// Columns sized to their contents, the last stretched, no row numbers, not editable.
inline QTableWidget* makeResultTable(QWidget* parent, const QString& object_name,
                                     const QStringList& headers, int min_width) {
  auto* table = new QTableWidget(0, static_cast<int>(headers.size()), parent);
  table->setObjectName(object_name);
  table->setHorizontalHeaderLabels(headers);
  table->verticalHeader()->setVisible(false);
  table->setEditTriggers(QAbstractItemView::NoEditTriggers);
  table->horizontalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
  table->horizontalHeader()->setStretchLastSection(true);
  table->setMinimumWidth(min_width);
  return table;
}

// Wrapping, selectable, top-left aligned, at least `lines` lines high.
inline QLabel* makeSummaryLabel(QWidget* parent, int lines, const QString& text = QString()) {
  auto* label = new QLabel(text, parent);
  label->setWordWrap(true);
  label->setTextInteractionFlags(Qt::TextSelectableByMouse);
  label->setMinimumHeight(lines * label->fontMetrics().lineSpacing());
  label->setAlignment(Qt::AlignLeft | Qt::AlignTop);
  return label;
}

// The dialogs' layout: the settings column left, the plots right (taking the width), the summary
// and the button row under both.
inline void layOutStudyDialog(QDialog* dialog, QLayout* left, QLayout* plots, QWidget* summary,
                              QLayout* buttons) {
  auto* body = new QHBoxLayout;
  body->addLayout(left, 0);
  body->addLayout(plots, 1);
  auto* layout = new QVBoxLayout(dialog);
  layout->addLayout(body, 1);
  layout->addWidget(summary);
  layout->addLayout(buttons);
}

// The row that starts a study: its button, Cancel (disabled until it runs) and the progress bar
// (range 0 … 1 until the study says how many steps it has) taking the rest of the width.
struct RunRow {
  QPushButton* run = nullptr;
  QPushButton* cancel = nullptr;
  QProgressBar* progress = nullptr;
  QHBoxLayout* layout = nullptr;
};
inline RunRow makeRunRow(QWidget* parent, const QString& run_text) {
  RunRow r;
  r.run = new QPushButton(run_text, parent);
  r.cancel = new QPushButton(QObject::tr("Cancel"), parent);
  r.cancel->setEnabled(false);
  r.progress = new QProgressBar(parent);
  r.progress->setRange(0, 1);
  r.layout = new QHBoxLayout;
  r.layout->addWidget(r.run);
  r.layout->addWidget(r.cancel);
  r.layout->addWidget(r.progress, 1);
  return r;
}

}  // namespace flexteach::ui::views
