#include "flexteach/ui/views/identify_dialog.hpp"

#include <QCheckBox>
#include <QComboBox>
#include <QFileDialog>
#include <QFormLayout>
#include <QGridLayout>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QLineEdit>
#include <QProgressBar>
#include <QPushButton>
#include <QTableWidget>
#include <QVBoxLayout>
#include <cmath>

#include "../presenters/text.hpp"
#include "flexteach/common/validate.hpp"
#include "flexteach/ui/app/settings.hpp"
#include "flexteach/ui/plot/plot_panel.hpp"
#include "flexteach/ui/presenters/identify_presenter.hpp"
#include "flexteach/ui/presenters/identify_view_model.hpp"
#include "view_parts.hpp"

namespace flexteach::ui {

namespace {

using identification::BeltParam;

const char* const kRoles[] = {"Time", "Input u", "Motor position", "Load position"};
constexpr BeltParam kIdentifyParams[] = {BeltParam::kJ_M, BeltParam::kJ_L, BeltParam::kK_L,
                                         BeltParam::kD_L, BeltParam::kKp,  BeltParam::kKv};

// "#N" of a spec, as a combo index (0-based column), or -1.
int columnIndex(const std::optional<storage::ChannelSpec>& s) {
  if (!s || s->column.size() < 2 || s->column[0] != '#') return -1;
  return std::stoi(s->column.substr(1)) - 1;
}

}  // namespace

IdentifyDialog::IdentifyDialog(IdentifyPresenter* presenter, QWidget* parent)
    : QDialog(parent), presenter_(presenter) {
  setObjectName(QStringLiteral("identifyDialog"));
  setWindowTitle(tr("Identify the Belt Model from a Measured Log"));
  // In tab order: the form, the results, the buttons.
  QFormLayout* form = buildForm();
  createResultWidgets();
  buildLayout(form);
  connectControls();
  if (presenter_->hasLog()) fillColumns();
  if (presenter_->result()) showResult();
}

// The log, its column mapping, the free parameters and the Fit row.
QFormLayout* IdentifyDialog::buildForm() {
  auto* form = new QFormLayout;
  form->setFieldGrowthPolicy(QFormLayout::ExpandingFieldsGrow);
  path_ = new QLineEdit(this);
  path_->setPlaceholderText(
      tr("CSV or TwinCAT Scope log: type a path and press Enter, or Browse…"));
  browse_ = new QPushButton(tr("Browse…"), this);
  auto* file_row = new QHBoxLayout;
  file_row->addWidget(path_, 1);
  file_row->addWidget(browse_);
  form->addRow(tr("Measured log"), file_row);
  for (int i = 0; i < 4; ++i) {
    boxes_[i] = new QComboBox(this);
    boxes_[i]->setEnabled(false);
    form->addRow(tr(kRoles[i]), boxes_[i]);
  }
  boxes_[1]->setToolTip(
      tr("Without an input column the input is the project's own taught data "
         "(the compensated u), the log starting with the move."));
  auto* free_grid = new QGridLayout;
  for (int i = 0; i < static_cast<int>(identification::kBeltParamCount); ++i) {
    const BeltParam p = kIdentifyParams[i];
    free_[i] = new QCheckBox(QString::fromUtf8(identification::beltParamName(p).data()), this);
    free_[i]->setToolTip(QString::fromUtf8(identification::beltParamUnit(p).data()));
    free_[i]->setChecked(i < 4);
    free_grid->addWidget(free_[i], i / 3, i % 3);
  }
  form->addRow(tr("Fit"), free_grid);
  const views::RunRow row = views::makeRunRow(this, tr("Fit"));
  fit_ = row.run;
  fit_->setEnabled(false);
  cancel_ = row.cancel;
  progress_ = row.progress;
  progress_->setValue(0);
  form->addRow(row.layout);
  return form;
}

// The identified table, the fit plot and the summary.
void IdentifyDialog::createResultWidgets() {
  // The interval's half-width in the parameter's unit, and apart from it the same relative to
  // the value: one column for one kind of number.
  table_ = views::makeResultTable(this, QStringLiteral("identifyTable"),
                                  {tr("Parameter"), tr("Project"), tr("Identified"),
                                   tr("± 95 % interval"), tr("Unit"), tr("± relative [%]")},
                                  560);

  plot_ = new PlotPanel(this);
  plot_->setObjectName(QStringLiteral("identifyPlot"));
  summary_ = views::makeSummaryLabel(
      this, 3,
      tr("Fits the belt model to the measured motor and/or load position by "
         "least squares; the intervals are 95 % (from the Jacobian)."));
}

void IdentifyDialog::buildLayout(QFormLayout* form) {
  apply_ = new QPushButton(tr("Use Identified Model"), this);
  apply_->setEnabled(false);
  apply_->setToolTip(tr("Sets the identified values on the open project (one undo step)."));
  close_ = new QPushButton(tr("Close"), this);
  auto* buttons = new QHBoxLayout;
  buttons->addWidget(apply_);
  buttons->addStretch(1);
  buttons->addWidget(close_);

  auto* left = new QVBoxLayout;
  left->addLayout(form);
  left->addWidget(table_, 1);
  auto* plots = new QVBoxLayout;
  plots->addWidget(plot_);
  views::layOutStudyDialog(this, left, plots, summary_, buttons);
  resize(1250, 760);
}

void IdentifyDialog::connectControls() {
  // Enter in the path field loads the log; it must not also press a default button (Fit).
  for (QPushButton* b : findChildren<QPushButton*>()) b->setAutoDefault(false);
  connect(browse_, &QPushButton::clicked, this, &IdentifyDialog::browse);
  connect(path_, &QLineEdit::returnPressed, this, [this] {
    const QString typed = path_->text().trimmed();
    if (!typed.isEmpty() && typed != presenter_->logPath()) setLogPath(typed);
  });
  connect(fit_, &QPushButton::clicked, this, [this] { presenter_->run(columns(), freeParams()); });
  connect(cancel_, &QPushButton::clicked, presenter_, &IdentifyPresenter::cancel);
  connect(apply_, &QPushButton::clicked, presenter_, &IdentifyPresenter::applyIdentified);
  connect(close_, &QPushButton::clicked, this, &QDialog::close);
  connect(presenter_, &IdentifyPresenter::logLoaded, this, &IdentifyDialog::fillColumns);
  connect(presenter_, &IdentifyPresenter::busyChanged, this, &IdentifyDialog::setBusy);
  connect(presenter_, &IdentifyPresenter::finished, this, &IdentifyDialog::showResult);
  connect(presenter_, &IdentifyPresenter::failed, this,
          [this](const QString& m) { summary_->setText(tr("The fit failed: %1").arg(m)); });
  connect(presenter_, &IdentifyPresenter::cancelled, this,
          [this] { summary_->setText(tr("Cancelled.")); });
}

bool IdentifyDialog::setLogPath(const QString& path) { return presenter_->loadLog(path); }

void IdentifyDialog::browse() {
  const QString file = QFileDialog::getOpenFileName(this, tr("Measured Log"), WorkFolder::get(),
                                                    tr("Logs (*.csv *.txt *.dat);;All files (*)"));
  if (file.isEmpty()) return;
  WorkFolder::remember(file);
  setLogPath(file);
}

void IdentifyDialog::fillColumns() {
  path_->setText(presenter_->logPath());
  const QStringList labels = presenter_->columnLabels();
  const auto& g = presenter_->guessedColumns();
  const int guess[] = {columnIndex(g.channels.time), columnIndex(g.input),
                       columnIndex(g.channels.motor), columnIndex(g.channels.load)};
  for (int i = 0; i < 4; ++i) {
    QComboBox* b = boxes_[i];
    b->clear();
    if (i == 1) b->addItem(tr("(none: the project's taught data)"), -1);
    if (i >= 2) b->addItem(tr("(none)"), -1);
    for (int c = 0; c < labels.size(); ++c) b->addItem(labels[c], c);
    const int at = b->findData(guess[i]);
    b->setCurrentIndex(at >= 0 ? at : 0);
    b->setEnabled(true);
  }
  fit_->setEnabled(!presenter_->isBusy());
}

pipeline::IdentifyColumns IdentifyDialog::columns() const {
  pipeline::IdentifyColumns c;
  auto spec = [this](int role) -> std::optional<storage::ChannelSpec> {
    const int col = boxes_[role]->currentData().toInt();
    if (col < 0 || !boxes_[role]->isEnabled()) return std::nullopt;
    return storage::ChannelSpec{"#" + std::to_string(col + 1), std::nullopt};
  };
  if (auto t = spec(0)) c.channels.time = *t;
  c.input = spec(1);
  c.channels.motor = spec(2);
  c.channels.load = spec(3);
  return c;
}

std::vector<BeltParam> IdentifyDialog::freeParams() const {
  std::vector<BeltParam> out;
  for (int i = 0; i < static_cast<int>(identification::kBeltParamCount); ++i) {
    if (free_[i]->isChecked()) out.push_back(kIdentifyParams[i]);
  }
  return out;
}

void IdentifyDialog::setBusy(bool busy) {
  fit_->setEnabled(!busy && presenter_->hasLog());
  cancel_->setEnabled(busy);
  // While fitting: a busy indicator (the fit has no fixed number of steps). Idle: empty, so a
  // finished earlier fit never reads "100 %" next to a new "Fitting…"; showResult fills it.
  progress_->setRange(0, busy ? 0 : 1);
  progress_->setValue(0);
  progress_->setTextVisible(false);
  if (busy) summary_->setText(tr("Fitting…"));
}

void IdentifyDialog::showResult() {
  const auto& r = *presenter_->result();
  const auto& f = r.fit;
  table_->setRowCount(static_cast<int>(f.identified.size()) + 1);
  auto set = [this](int row, int col, const QString& text) {
    auto* item = new QTableWidgetItem(text);
    if (col != 0 && col != 4) item->setTextAlignment(Qt::AlignRight | Qt::AlignVCenter);
    table_->setItem(row, col, item);
  };
  int row = 0;
  for (const auto& p : f.identified) {
    set(row, 0,
        QString::fromUtf8(identification::beltParamName(p.param).data()) +
            (p.at_bound ? tr(" (at bound)") : QString()));
    set(row, 1, numberText(p.initial));
    set(row, 2, numberText(p.value));
    const double half = f.t_quantile * p.std_error;
    set(row, 3, QString::number(half, 'g', 3));
    set(row, 4, QString::fromUtf8(identification::beltParamUnit(p.param).data()));
    set(row, 5,
        p.value != 0.0 ? QString::number(100.0 * half / std::abs(p.value), 'g', 3)
                       : QStringLiteral("—"));
    ++row;
  }
  set(row, 0, tr("log offset"));
  set(row, 1, numberText(f.offset_initial_s));
  set(row, 2, numberText(f.offset_s));
  set(row, 3, QString::number(f.t_quantile * f.offset_std_error, 'g', 3));
  set(row, 4, tr("s"));
  set(row, 5, QStringLiteral("—"));  // an offset near 0 s has no meaningful relative error
  plot_->setSpec(identifyPlotSpec(r));
  summary_->setText(identifySummary(r));
  progress_->setValue(1);
  progress_->setFormat(tr("Fitted"));
  progress_->setTextVisible(true);
  apply_->setEnabled(true);
}

QString IdentifyDialog::summaryText() const { return summary_->text(); }

}  // namespace flexteach::ui
