#include "flexteach/ui/views/frf_dialog.hpp"

#include "view_parts.hpp"

#include <QCheckBox>
#include <QGridLayout>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QProgressBar>
#include <QPushButton>
#include <QTableWidget>
#include <QVBoxLayout>

#include "flexteach/ui/plot/plot_panel.hpp"
#include "flexteach/ui/presenters/frf_presenter.hpp"
#include "flexteach/ui/presenters/frf_view_model.hpp"

namespace flexteach::ui {

namespace {

using identification::BeltParam;
constexpr BeltParam kFrfParams[] = {BeltParam::kJ_M, BeltParam::kJ_L, BeltParam::kK_L,
                                    BeltParam::kD_L, BeltParam::kKp,  BeltParam::kKv};

}  // namespace

FrfDialog::FrfDialog(FrfPresenter* presenter, QWidget* parent)
    : QDialog(parent), presenter_(presenter) {
  setObjectName(QStringLiteral("frfDialog"));
  setWindowTitle(tr("Frequency Response of the Measurement"));
  source_ = new QLabel(presenter_->sourceText(), this);
  source_->setWordWrap(true);
  auto* free_grid = new QGridLayout;
  free_grid->addWidget(new QLabel(tr("Fit"), this), 0, 0);
  for (int i = 0; i < static_cast<int>(identification::kBeltParamCount); ++i) {
    const BeltParam p = kFrfParams[i];
    free_[i] = new QCheckBox(QString::fromUtf8(identification::beltParamName(p).data()), this);
    free_[i]->setToolTip(QString::fromUtf8(identification::beltParamUnit(p).data()));
    free_[i]->setChecked(i < 4);
    free_grid->addWidget(free_[i], i / 3, 1 + i % 3);
  }
  const views::RunRow row = views::makeRunRow(this, tr("Fit"));
  fit_ = row.run;
  cancel_ = row.cancel;
  progress_ = row.progress;
  QHBoxLayout* run_row = row.layout;

  table_ = views::makeResultTable(
      this, QStringLiteral("frfTable"),
      {tr("Quantity"), tr("Project"), tr("Fitted"), tr("95 % interval"), tr("Unit")}, 640);

  plot_ = new PlotPanel(this);
  plot_->setObjectName(QStringLiteral("frfPlot"));
  summary_ = views::makeSummaryLabel(this, 3, tr("Estimating…"));
  apply_ = new QPushButton(tr("Use Fitted Model"), this);
  apply_->setEnabled(false);
  apply_->setToolTip(tr("Sets the fitted values on the open project (one undo step)."));
  auto* close = new QPushButton(tr("Close"), this);
  auto* buttons = new QHBoxLayout;
  buttons->addWidget(apply_);
  buttons->addStretch(1);
  buttons->addWidget(close);

  auto* left = new QVBoxLayout;
  left->addWidget(source_);
  left->addLayout(free_grid);
  left->addLayout(run_row);
  left->addWidget(table_, 1);
  auto* plots = new QVBoxLayout;
  plots->addWidget(plot_);
  views::layOutStudyDialog(this, left, plots, summary_, buttons);
  resize(1450, 820);

  connect(fit_, &QPushButton::clicked, this, [this] {
    summary_->setText(tr("Estimating and fitting…"));
    presenter_->run(freeParams());
  });
  connect(cancel_, &QPushButton::clicked, presenter_, &FrfPresenter::cancel);
  connect(apply_, &QPushButton::clicked, presenter_, &FrfPresenter::applyFitted);
  connect(close, &QPushButton::clicked, this, &QDialog::close);
  connect(presenter_, &FrfPresenter::busyChanged, this, &FrfDialog::setBusy);
  connect(presenter_, &FrfPresenter::finished, this, &FrfDialog::showResult);
  connect(presenter_, &FrfPresenter::failed, this,
          [this](const QString& m) { summary_->setText(tr("No frequency response: %1").arg(m)); });
  connect(presenter_, &FrfPresenter::cancelled, this,
          [this] { summary_->setText(tr("Cancelled.")); });
  setBusy(presenter_->isBusy());
  if (presenter_->result()) showResult();
}

std::vector<BeltParam> FrfDialog::freeParams() const {
  std::vector<BeltParam> out;
  for (int i = 0; i < static_cast<int>(identification::kBeltParamCount); ++i) {
    if (free_[i]->isChecked()) out.push_back(kFrfParams[i]);
  }
  return out;
}

void FrfDialog::setBusy(bool busy) {
  fit_->setEnabled(!busy && presenter_->hasSource());
  cancel_->setEnabled(busy);
  progress_->setRange(0, busy ? 0 : 1);
  progress_->setValue(busy ? 0 : 1);
  source_->setText(presenter_->sourceText());
}

void FrfDialog::showResult() {
  const FrfAnalysis& a = *presenter_->result();
  const auto rows = frfTableRows(a);
  table_->setRowCount(static_cast<int>(rows.size()));
  for (int r = 0; r < static_cast<int>(rows.size()); ++r) {
    const FrfTableRow& row = rows[static_cast<std::size_t>(r)];
    const QString cells[] = {row.quantity, row.project, row.fitted, row.interval, row.unit};
    for (int c = 0; c < 5; ++c) {
      auto* item = new QTableWidgetItem(cells[c]);
      if (c >= 1 && c <= 3) item->setTextAlignment(Qt::AlignRight | Qt::AlignVCenter);
      table_->setItem(r, c, item);
    }
  }
  if (auto bode = frfBodeData(a)) {
    plot_->setSpec(bodePlotSpec(*bode));
    summary_->setText(bode->summary);
  } else {
    plot_->clear();
    summary_->setText(QString::fromStdString(bode.error().message));
  }
  apply_->setEnabled(a.fit.has_value());
}

QString FrfDialog::summaryText() const { return summary_->text(); }

}  // namespace flexteach::ui
