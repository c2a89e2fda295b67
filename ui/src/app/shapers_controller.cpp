#include "flexteach/ui/app/shapers_controller.hpp"

#include <functional>

#include <QApplication>
#include <QClipboard>
#include <QDialog>
#include <QDialogButtonBox>
#include <QFuture>
#include <QHeaderView>
#include <QLabel>
#include <QMessageBox>
#include <QPushButton>
#include <QTableWidget>
#include <QVBoxLayout>
#include <QtConcurrent/QtConcurrentRun>

#include "flexteach/pipeline/study_records.hpp"
#include "flexteach/ui/plot/plot_panel.hpp"
#include "flexteach/ui/presenters/experiments_presenter.hpp"
#include "flexteach/ui/presenters/project_document.hpp"
#include "flexteach/ui/presenters/shaper_comparison_view_model.hpp"

namespace flexteach::ui {

namespace {

void showTable(QWidget* parent, const ShaperTable& t, const PlotSpec& plot_spec,
               std::function<void()> save) {
  auto* dialog = new QDialog(parent);
  dialog->setAttribute(Qt::WA_DeleteOnClose);
  dialog->setObjectName(QStringLiteral("shaperDialog"));
  dialog->setWindowTitle(QObject::tr("Input Shaping vs Feed-Forward"));
  auto* title = new QLabel(t.title, dialog);
  title->setWordWrap(true);
  auto* table =
      new QTableWidget(static_cast<int>(t.rows.size()), static_cast<int>(t.headers.size()), dialog);
  table->setHorizontalHeaderLabels(t.headers);
  table->setEditTriggers(QAbstractItemView::NoEditTriggers);
  table->verticalHeader()->hide();
  for (int r = 0; r < table->rowCount(); ++r) {
    for (int c = 0; c < table->columnCount(); ++c) {
      auto* item = new QTableWidgetItem(t.rows[static_cast<std::size_t>(r)][c]);
      if (c > 0) item->setTextAlignment(Qt::AlignRight | Qt::AlignVCenter);
      table->setItem(r, c, item);
    }
  }
  table->resizeColumnsToContents();
  auto* plot = new PlotPanel(dialog);
  plot->setObjectName(QStringLiteral("shaperPlot"));
  plot->setSpec(plot_spec);
  auto* note = new QLabel(t.note, dialog);
  note->setWordWrap(true);
  auto* buttons = new QDialogButtonBox(QDialogButtonBox::Close, dialog);
  QPushButton* copy = buttons->addButton(QObject::tr("Copy"), QDialogButtonBox::ActionRole);
  QObject::connect(copy, &QPushButton::clicked, dialog,
                   [text = shaperTableText(t)] { QApplication::clipboard()->setText(text); });
  if (save) {
    QPushButton* store =
        buttons->addButton(QObject::tr("Save to Log"), QDialogButtonBox::ActionRole);
    QObject::connect(store, &QPushButton::clicked, dialog, std::move(save));
  }
  QObject::connect(buttons, &QDialogButtonBox::rejected, dialog, &QDialog::close);
  auto* layout = new QVBoxLayout(dialog);
  layout->addWidget(title);
  layout->addWidget(table, 1);
  layout->addWidget(plot, 2);
  layout->addWidget(note);
  layout->addWidget(buttons);
  dialog->resize(960, 720);
  dialog->show();
}

}  // namespace

ShapersController::ShapersController(QWidget* window, ProjectDocument* document,
                                     ExperimentsPresenter* experiments)
    : QObject(window), window_(window), document_(document), experiments_(experiments) {}

void ShapersController::showDialog() {
  if (busy_) return;
  if (document_->kind() != io::ProjectKind::kBelt) {
    QMessageBox::information(window_, tr("Compare Input Shapers"),
                             tr("Input shaping is compared on belt projects."));
    return;
  }
  busy_ = true;
  emit message(tr("Comparing input shapers with the feed-forward…"));
  using Out = Result<pipeline::ShaperComparison>;
  QFuture<Out> future = QtConcurrent::run(
      [project = document_->project()] { return pipeline::compareShapers(project); });
  future.then(this, [this, project = document_->project()](Out result) {
    busy_ = false;
    emit finished(static_cast<bool>(result));
    if (!result) {
      QMessageBox::warning(window_, tr("Compare Input Shapers"),
                           QString::fromStdString(result.error().message));
      return;
    }
    emit message(tr("Input shaper comparison done"));
    std::function<void()> save;
    if (experiments_) {
      save = [this, record = pipeline::shaperComparisonRecord(project, *result)] {
        experiments_->saveRecord(record);
      };
    }
    showTable(window_, shaperTable(*result), shaperRobustnessPlot(*result), std::move(save));
  });
}

}  // namespace flexteach::ui
