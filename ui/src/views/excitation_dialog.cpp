#include "flexteach/ui/views/excitation_dialog.hpp"

#include "view_parts.hpp"

#include <QCheckBox>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QPushButton>
#include <QSpinBox>
#include <QTableWidget>
#include <QVBoxLayout>

#include "../presenters/text.hpp"
#include "flexteach/common/validate.hpp"
#include "flexteach/ui/plot/plot_panel.hpp"
#include "flexteach/ui/presenters/excitation_presenter.hpp"
#include "flexteach/ui/presenters/excitation_view_model.hpp"

namespace flexteach::ui {

namespace {

using excitation::SignalKind;

QDoubleSpinBox* spin(QWidget* parent, double lo, double hi, int decimals, const QString& suffix) {
  auto* s = new QDoubleSpinBox(parent);
  s->setRange(lo, hi);
  s->setDecimals(decimals);
  s->setSuffix(suffix);
  s->setKeyboardTracking(false);
  return s;
}

}  // namespace

ExcitationDialog::ExcitationDialog(ExcitationPresenter* presenter, QWidget* parent)
    : QDialog(parent), presenter_(presenter) {
  setObjectName(QStringLiteral("excitationDialog"));
  setWindowTitle(tr("Design an Excitation"));
  // In tab order: the form, the results, the buttons.
  QFormLayout* form = buildForm();
  createResultWidgets();
  QHBoxLayout* buttons = buildButtons();
  auto* plots = new QVBoxLayout;
  plots->addWidget(signal_plot_, 1);
  plots->addWidget(spectrum_plot_, 1);
  auto* left = new QVBoxLayout;
  left->addLayout(form);
  left->addWidget(limits_, 1);
  views::layOutStudyDialog(this, left, plots, summary_, buttons);
  resize(1250, 780);
  connectControls();
  if (auto o = presenter_->initialOptions()) {
    setOptions(*o);
  } else {
    summary_->setText(QString::fromStdString(o.error().message));
    design_->setEnabled(false);
  }
  updateEnabled();
  if (presenter_->result()) showResult();
}

// Kind, band, duration or periods, amplitude and the Design button.
QFormLayout* ExcitationDialog::buildForm() {
  kind_ = new QComboBox(this);
  kind_->addItem(tr("Multisine (Schroeder phases, periodic)"), int(SignalKind::kMultisine));
  kind_->addItem(tr("PRBS (maximum-length, periodic)"), int(SignalKind::kPrbs));
  kind_->addItem(tr("Linear chirp"), int(SignalKind::kChirpLinear));
  kind_->addItem(tr("Logarithmic chirp"), int(SignalKind::kChirpLog));
  f_low_ = spin(this, 0.001, 1e5, 3, tr(" Hz"));
  f_high_ = spin(this, 0.001, 1e5, 3, tr(" Hz"));
  default_band_ = new QPushButton(tr("Model's Band"), this);
  default_band_->setToolTip(tr("[f_r/5, min(3 f_r, 0.4/T)] around the belt resonance f_r"));
  auto* band = new QHBoxLayout;
  band->addWidget(f_low_, 1);
  band->addWidget(new QLabel(tr("…"), this));
  band->addWidget(f_high_, 1);
  band->addWidget(default_band_);
  duration_ = spin(this, 0.001, 1e4, 3, tr(" s"));
  periods_ = new QSpinBox(this);
  periods_->setRange(1, 1000);
  amplitude_ = spin(this, 0.0, 100.0, 6, tr(" rad"));
  largest_ = new QCheckBox(tr("largest within the motor limits"), this);
  auto* amp = new QHBoxLayout;
  amp->addWidget(amplitude_, 1);
  amp->addWidget(largest_);
  auto* form = new QFormLayout;
  form->addRow(tr("Kind"), kind_);
  form->addRow(tr("Band"), band);
  form->addRow(tr("Duration (chirps)"), duration_);
  form->addRow(tr("Periods (periodic)"), periods_);
  form->addRow(tr("Amplitude"), amp);
  design_ = new QPushButton(tr("Design"), this);
  design_->setDefault(true);
  form->addRow(design_);
  return form;
}

// The achieved peaks against the limits, the signal and spectrum plots, the summary.
void ExcitationDialog::createResultWidgets() {
  limits_ = views::makeResultTable(
      this, QStringLiteral("excitationLimits"),
      {tr("Peak of"), tr("Achieved"), tr("Limit"), tr("Used"), tr("Unit")}, 520);

  signal_plot_ = new PlotPanel(this);
  signal_plot_->setObjectName(QStringLiteral("excitationSignalPlot"));
  spectrum_plot_ = new PlotPanel(this);
  spectrum_plot_->setObjectName(QStringLiteral("excitationSpectrumPlot"));
  summary_ = views::makeSummaryLabel(this, 3, tr("Choose the signal and press Design."));
}

QHBoxLayout* ExcitationDialog::buildButtons() {
  export_ = new QPushButton(tr("Export…"), this);
  export_->setToolTip(tr("Write the excitation's taught data with the Export dialog"));
  save_ = new QPushButton(tr("Save to Log"), this);
  save_->setToolTip(tr("Store it in the experiment log as a run of kind \"excitation\""));
  close_ = new QPushButton(tr("Close"), this);
  auto* buttons = new QHBoxLayout;
  buttons->addWidget(export_);
  buttons->addWidget(save_);
  buttons->addStretch(1);
  buttons->addWidget(close_);
  return buttons;
}

void ExcitationDialog::connectControls() {
  connect(design_, &QPushButton::clicked, this, [this] {
    summary_->setText(tr("Designing…"));
    presenter_->design(options());
  });
  connect(default_band_, &QPushButton::clicked, this, [this] {
    if (auto b = presenter_->defaultBand()) {
      f_low_->setValue(b->f_low_hz);
      f_high_->setValue(b->f_high_hz);
    } else {
      summary_->setText(QString::fromStdString(b.error().message));
    }
  });
  connect(kind_, &QComboBox::currentIndexChanged, this, &ExcitationDialog::updateEnabled);
  connect(largest_, &QCheckBox::toggled, this, &ExcitationDialog::updateEnabled);
  connect(export_, &QPushButton::clicked, this, &ExcitationDialog::exportRequested);
  connect(save_, &QPushButton::clicked, presenter_, &ExcitationPresenter::saveToLog);
  connect(close_, &QPushButton::clicked, this, &QDialog::close);
  connect(presenter_, &ExcitationPresenter::busyChanged, this, &ExcitationDialog::setBusy);
  connect(presenter_, &ExcitationPresenter::finished, this, &ExcitationDialog::showResult);
  connect(presenter_, &ExcitationPresenter::failed, this,
          [this](const QString& m) { summary_->setText(tr("No excitation: %1").arg(m)); });
}

pipeline::ExcitationOptions ExcitationDialog::options() const {
  pipeline::ExcitationOptions o;
  o.kind = static_cast<SignalKind>(kind_->currentData().toInt());
  o.band = excitation::Band{f_low_->value(), f_high_->value()};
  const bool chirp = *o.kind == SignalKind::kChirpLinear || *o.kind == SignalKind::kChirpLog;
  if (chirp) {
    o.duration_s = duration_->value();
  } else {
    o.periods = periods_->value();
  }
  o.amplitude = largest_->isChecked() ? 0.0 : amplitude_->value();
  return o;
}

void ExcitationDialog::setOptions(const pipeline::ExcitationOptions& o) {
  if (o.kind) kind_->setCurrentIndex(kind_->findData(int(*o.kind)));
  if (o.band) {
    f_low_->setValue(o.band->f_low_hz);
    f_high_->setValue(o.band->f_high_hz);
  }
  if (o.duration_s) duration_->setValue(*o.duration_s);
  if (o.periods) periods_->setValue(*o.periods);
  const double a = o.amplitude.value_or(0.0);
  largest_->setChecked(a == 0.0);
  if (a > 0) amplitude_->setValue(a);
  updateEnabled();
}

void ExcitationDialog::updateEnabled() {
  const auto kind = static_cast<SignalKind>(kind_->currentData().toInt());
  const bool chirp = kind == SignalKind::kChirpLinear || kind == SignalKind::kChirpLog;
  duration_->setEnabled(chirp);
  periods_->setEnabled(!chirp);
  amplitude_->setEnabled(!largest_->isChecked());
  const bool has = static_cast<bool>(presenter_->result()) && !presenter_->isBusy();
  export_->setEnabled(has);
  save_->setEnabled(has);
}

void ExcitationDialog::setBusy(bool busy) {
  design_->setEnabled(!busy);
  updateEnabled();
}

void ExcitationDialog::showResult() {
  const pipeline::ExcitationRun& run = *presenter_->result();
  const auto rows = excitationLimitRows(run);
  limits_->setRowCount(static_cast<int>(rows.size()));
  for (int i = 0; i < static_cast<int>(rows.size()); ++i) {
    const ExcitationLimitRow& r = rows[static_cast<std::size_t>(i)];
    const QString cells[] = {
        r.quantity + (r.binding ? tr("  (binding)") : QString()), numberText(r.peak),
        r.limit ? numberText(*r.limit) : tr("—"),
        r.limit ? QString::number(100.0 * r.ratio, 'f', 1) + QStringLiteral(" %") : tr("—"),
        r.unit};
    for (int c = 0; c < 5; ++c) {
      auto* item = new QTableWidgetItem(cells[c]);
      if (c >= 1 && c <= 3) item->setTextAlignment(Qt::AlignRight | Qt::AlignVCenter);
      if (r.binding) {
        QFont f = item->font();
        f.setBold(true);
        item->setFont(f);
      }
      limits_->setItem(i, c, item);
    }
  }
  signal_plot_->setSpec(excitationSignalSpec(run));
  spectrum_plot_->setSpec(excitationSpectrumSpec(run));
  summary_->setText(excitationSummary(run));
  updateEnabled();
}

QString ExcitationDialog::summaryText() const { return summary_->text(); }

}  // namespace flexteach::ui
