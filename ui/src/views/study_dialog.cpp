#include "flexteach/ui/views/study_dialog.hpp"

#include "view_parts.hpp"

#include <QApplication>
#include <QCheckBox>
#include <QClipboard>
#include <QComboBox>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QProgressBar>
#include <QPushButton>
#include <QSpinBox>
#include <QSplitter>
#include <QVBoxLayout>
#include <nlohmann/json.hpp>

#include "flexteach/ui/plot/plot_panel.hpp"
#include "flexteach/ui/presenters/study_presenter.hpp"
#include "flexteach/ui/presenters/study_view_model.hpp"
#include "flexteach/ui/views/number_spin_box.hpp"

namespace flexteach::ui {

namespace {

NumberSpinBox* numberField(QWidget* parent, double value, double lo, double hi,
                           const QString& suffix) {
  auto* f = new NumberSpinBox(parent);
  f->setRange(lo, hi);
  f->setValue(value);
  f->setSuffix(suffix);
  return f;
}

const char* const kLimitLabels[] = {"velocity", "acceleration", "torque", "torque rate",
                                    "spike height"};
const char* const kLimitUnits[] = {" rad/s", " rad/s²", " N·m", " N·m/s", " rad/s"};

}  // namespace

StudyDialog::StudyDialog(Mode mode, StudyPresenter* presenter, QWidget* parent)
    : QDialog(parent), mode_(mode), presenter_(presenter) {
  const bool tune = mode == Mode::kTune;
  setObjectName(tune ? QStringLiteral("tuneDialog") : QStringLiteral("robustnessDialog"));
  setWindowTitle(tune ? tr("Tune the Filter Pole γ") : tr("Robustness to Model Errors"));
  QWidget* settings = buildSettings();  // in tab order: settings, results, buttons
  createResultWidgets();
  QHBoxLayout* buttons = buildButtons();
  auto* left = new QVBoxLayout;
  left->addWidget(settings);
  left->addStretch(1);
  auto* plots = new QVBoxLayout;
  plots->addWidget(plot_, 3);
  plots->addWidget(mc_plot_, 2);
  views::layOutStudyDialog(this, left, plots, summary_, buttons);
  resize(1200, 820);
  connectControls();
  if (tune ? presenter_->tuneResult().has_value() : presenter_->robustnessResult().has_value()) {
    showResult();
  }
}

// The study's fields and the Run row.
QWidget* StudyDialog::buildSettings() {
  const bool tune = mode_ == Mode::kTune;
  auto* settings = new QWidget(this);
  auto* form = new QFormLayout(settings);
  form->setFieldGrowthPolicy(QFormLayout::ExpandingFieldsGrow);
  if (tune) {
    buildTuneForm(form);
  } else {
    buildRobustnessForm(form);
  }
  const views::RunRow row = views::makeRunRow(this, tr("Run"));
  run_ = row.run;
  run_->setDefault(true);
  cancel_ = row.cancel;
  progress_ = row.progress;
  progress_->setValue(0);
  form->addRow(row.layout);
  return settings;
}

void StudyDialog::createResultWidgets() {
  const bool tune = mode_ == Mode::kTune;
  plot_ = new PlotPanel(this);
  plot_->setObjectName(QStringLiteral("studyPlot"));
  mc_plot_ = new PlotPanel(this);
  mc_plot_->setObjectName(QStringLiteral("monteCarloPlot"));
  mc_plot_->setVisible(false);
  summary_ = views::makeSummaryLabel(this, 5);  // up to five lines
  summary_->setText(tune ? tr("Scans γ on a log grid and simulates the whole pipeline at every "
                              "point; the limits are checked on the simulated motor.")
                         : tr("Applies the taught data designed on the model to plants whose "
                              "parameters differ from it."));
}

QHBoxLayout* StudyDialog::buildButtons() {
  const bool tune = mode_ == Mode::kTune;
  apply_ = new QPushButton(tr("Use Recommended γ"), this);
  apply_->setEnabled(false);
  apply_->setVisible(tune);
  save_ = new QPushButton(tr("Save to Log"), this);
  save_->setEnabled(false);
  copy_ = new QPushButton(tr("Copy JSON"), this);
  copy_->setEnabled(false);
  close_ = new QPushButton(tr("Close"), this);
  auto* buttons = new QHBoxLayout;
  buttons->addWidget(apply_);
  buttons->addWidget(save_);
  buttons->addWidget(copy_);
  buttons->addStretch(1);
  buttons->addWidget(close_);
  return buttons;
}

void StudyDialog::connectControls() {
  const bool tune = mode_ == Mode::kTune;
  connect(run_, &QPushButton::clicked, this, &StudyDialog::startStudy);
  connect(cancel_, &QPushButton::clicked, presenter_, &StudyPresenter::cancel);
  connect(close_, &QPushButton::clicked, this, &QDialog::close);
  connect(apply_, &QPushButton::clicked, presenter_, &StudyPresenter::applyRecommendedGamma);
  connect(save_, &QPushButton::clicked, this, &StudyDialog::saveRequested);
  connect(copy_, &QPushButton::clicked, this, &StudyDialog::copyJson);
  connect(presenter_, &StudyPresenter::busyChanged, this, &StudyDialog::setBusy);
  connect(presenter_, &StudyPresenter::progress, this, [this](int done, int total) {
    progress_->setRange(0, total);
    progress_->setValue(done);
  });
  connect(presenter_, tune ? &StudyPresenter::tuneFinished : &StudyPresenter::robustnessFinished,
          this, &StudyDialog::showResult);
  if (tune) {
    // Applying the recommendation (or undoing it) relabels the markers.
    connect(presenter_, &StudyPresenter::projectGammaChanged, this, [this] {
      if (presenter_->tuneResult())
        plot_->setSpec(tunePlotSpec(*presenter_->tuneResult(), presenter_->projectGamma()));
    });
  }
  connect(presenter_, &StudyPresenter::failed, this,
          [this](const QString& m) { summary_->setText(tr("The study failed: %1").arg(m)); });
  connect(presenter_, &StudyPresenter::cancelled, this,
          [this] { summary_->setText(tr("Cancelled.")); });
}

void StudyDialog::buildTuneForm(QFormLayout* form) {
  tolerance_ = numberField(this, 1e-4, 1e-12, 1.0, tr(" rad"));
  form->addRow(tr("Settling tolerance"), tolerance_);
  margin_ = numberField(this, 0.0, 0.0, 50.0, tr(" %"));
  margin_->setToolTip(tr("Every limit is lowered by this fraction before it is checked."));
  form->addRow(tr("Safety margin"), margin_);
  for (int i = 0; i < 5; ++i) {
    limit_checks_[i] = new QCheckBox(tr(kLimitLabels[i]), this);
    limit_fields_[i] = numberField(this, 1.0, 0.0, 1e12, QString::fromUtf8(kLimitUnits[i]));
    limit_fields_[i]->setEnabled(false);
    connect(limit_checks_[i], &QCheckBox::toggled, limit_fields_[i], &QWidget::setEnabled);
    form->addRow(limit_checks_[i], limit_fields_[i]);
  }
  points_ = new QSpinBox(this);
  points_->setRange(5, 401);
  points_->setValue(41);
  form->addRow(tr("Scan points"), points_);
}

void StudyDialog::buildRobustnessForm(QFormLayout* form) {
  param_ = new QComboBox(this);
  param2_ = new QComboBox(this);
  param2_->addItem(tr("none"));
  for (pipeline::PlantParam p : pipeline::kAllPlantParams) {
    const QString name = QString::fromLatin1(pipeline::plantParamName(p).data());
    param_->addItem(name);
    param2_->addItem(name);
  }
  form->addRow(tr("Parameter"), param_);
  form->addRow(tr("Second parameter"), param2_);
  low_ = numberField(this, -20.0, -89.0, 1000.0, tr(" %"));
  high_ = numberField(this, 20.0, -89.0, 1000.0, tr(" %"));
  form->addRow(tr("Error from"), low_);
  form->addRow(tr("Error to"), high_);
  points_ = new QSpinBox(this);
  points_->setRange(3, 401);
  points_->setValue(41);
  form->addRow(tr("Grid points"), points_);
  threshold_ = numberField(this, 5.0, 0.01, 99.0, tr(" % of uncomp."));
  form->addRow(tr("Threshold"), threshold_);
  mc_count_ = new QSpinBox(this);
  mc_count_->setRange(0, 100000);
  mc_count_->setValue(0);
  mc_count_->setSpecialValueText(tr("off"));
  form->addRow(tr("Monte Carlo plants"), mc_count_);
  spread_ = numberField(this, 10.0, 0.01, 90.0, tr(" %"));
  form->addRow(tr("Monte Carlo spread ±"), spread_);
  seed_ = new QSpinBox(this);
  seed_->setRange(0, 1 << 30);
  seed_->setValue(1);
  form->addRow(tr("Seed"), seed_);
}

void StudyDialog::setLimits(const trajectory::MotorLimits& limits) {
  if (mode_ != Mode::kTune) return;
  const std::optional<double> values[] = {limits.velocity, limits.acceleration, limits.torque};
  for (int i = 0; i < 3; ++i) {
    limit_checks_[i]->setChecked(values[i].has_value());
    if (values[i]) limit_fields_[i]->setValue(*values[i]);
  }
}

pipeline::TuneParams StudyDialog::tuneParams() const {
  pipeline::TuneParams p;
  if (mode_ != Mode::kTune) return p;
  p.tolerance = tolerance_->value();
  p.margin = margin_->value() / 100.0;
  p.scan_points = points_->value();
  pipeline::TuneLimits l;
  std::optional<double>* fields[] = {&l.velocity, &l.acceleration, &l.torque, &l.torque_rate,
                                     &l.spike};
  for (int i = 0; i < 5; ++i) {
    if (limit_checks_[i]->isChecked()) *fields[i] = limit_fields_[i]->value();
  }
  p.limits = l;
  return p;
}

pipeline::RobustnessParams StudyDialog::robustnessParams() const {
  pipeline::RobustnessParams p;
  if (mode_ != Mode::kRobustness) return p;
  p.grid = {pipeline::kAllPlantParams[param_->currentIndex()]};
  if (param2_->currentIndex() > 0) {
    p.grid.push_back(pipeline::kAllPlantParams[param2_->currentIndex() - 1]);
  }
  p.range_low = low_->value() / 100.0;
  p.range_high = high_->value() / 100.0;
  p.points = points_->value();
  p.threshold_ratio = threshold_->value() / 100.0;
  p.monte_carlo = mc_count_->value();
  p.spread = spread_->value() / 100.0;
  p.seed = static_cast<std::uint64_t>(seed_->value());
  return p;
}

void StudyDialog::startStudy() {
  summary_->setText(tr("Running…"));
  if (mode_ == Mode::kTune) {
    presenter_->runTune(tuneParams());
  } else {
    presenter_->runRobustness(robustnessParams());
  }
}

void StudyDialog::setBusy(bool busy) {
  run_->setEnabled(!busy);
  cancel_->setEnabled(busy);
  if (busy) {
    progress_->setRange(0, 0);  // busy until the first report
  } else {
    progress_->setRange(0, 1);
    progress_->setValue(1);
  }
}

void StudyDialog::showResult() {
  if (mode_ == Mode::kTune) {
    const auto& r = *presenter_->tuneResult();
    plot_->setSpec(tunePlotSpec(r, presenter_->projectGamma()));
    const auto& max = presenter_->maxLimits();
    summary_->setText(tuneSummary(r, max ? &*max : nullptr));
    apply_->setEnabled(r.recommended.has_value());
    if (r.recommended) {
      apply_->setText(tr("Use γ = %1 rad/s")
                          .arg(presenter_->gammaToApply().value_or(r.recommended->gamma), 0, 'g',
                               kShownGammaDigits));
    }
  } else {
    const auto& r = *presenter_->robustnessResult();
    plot_->setSpec(robustnessPlotSpec(r));
    mc_plot_->setVisible(!r.monte_carlo.empty());
    if (!r.monte_carlo.empty()) mc_plot_->setSpec(monteCarloPlotSpec(r));
    summary_->setText(robustnessSummary(r));
  }
  save_->setEnabled(true);
  copy_->setEnabled(true);
}

QString StudyDialog::summaryText() const { return summary_->text(); }

void StudyDialog::copyJson() {
  nlohmann::json j;
  if (mode_ == Mode::kTune && presenter_->tuneResult())
    j = pipeline::toJson(*presenter_->tuneResult());
  if (mode_ == Mode::kRobustness && presenter_->robustnessResult()) {
    j = pipeline::toJson(*presenter_->robustnessResult());
  }
  QApplication::clipboard()->setText(QString::fromStdString(j.dump(2)));
}

}  // namespace flexteach::ui
