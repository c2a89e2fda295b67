#include "flexteach/ui/views/export_dialog.hpp"

#include <QCheckBox>
#include <QComboBox>
#include <QDialogButtonBox>
#include <QDoubleSpinBox>
#include <QFontDatabase>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QPlainTextEdit>
#include <QPushButton>
#include <QSignalBlocker>
#include <QSpinBox>
#include <QStyle>
#include <QVBoxLayout>

#include "flexteach/ui/presenters/export_presenter.hpp"

namespace flexteach::ui {

namespace ex = io::exporting;

namespace {

QDoubleSpinBox* number(QWidget* parent, double lo, double hi, int decimals, const QString& suffix,
                       const QString& tip) {
  auto* s = new QDoubleSpinBox(parent);
  s->setRange(lo, hi);
  s->setDecimals(decimals);
  s->setSuffix(suffix);
  s->setToolTip(tip);
  s->setKeyboardTracking(false);
  return s;
}

}  // namespace

ExportDialog::ExportDialog(ExportPresenter* presenter, QWidget* parent)
    : QDialog(parent), presenter_(presenter) {
  setWindowTitle(tr("Export Taught Data"));
  setObjectName(QStringLiteral("exportDialog"));
  createFields();
  auto* buttons = new QDialogButtonBox(QDialogButtonBox::Close, this);
  export_ = buttons->addButton(tr("Export…"), QDialogButtonBox::AcceptRole);
  connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
  connect(export_, &QPushButton::clicked, this, &ExportDialog::exportRequested);

  auto* columns = new QHBoxLayout;
  columns->addLayout(buildForm());
  auto* right = new QVBoxLayout;
  right->addWidget(new QLabel(tr("Preview (first lines):"), this));
  right->addWidget(preview_, 1);
  auto* status = new QHBoxLayout;
  status->addWidget(status_icon_, 0, Qt::AlignTop);
  status->addWidget(totals_, 1);
  right->addLayout(status);
  columns->addLayout(right, 1);
  auto* layout = new QVBoxLayout(this);
  layout->addLayout(columns, 1);
  layout->addWidget(buttons);
  resize(1000, 600);

  loadParams(presenter_->params());
  connectFields();
  connect(presenter_, &ExportPresenter::previewChanged, this, &ExportDialog::showPreview);
  pushParams();
}

void ExportDialog::createFields() {
  format_ = new QComboBox(this);
  const std::pair<ex::Format, QString> formats[] = {
      {ex::Format::kCsv, tr("Neutral CSV (metadata, %.17g)")},
      {ex::Format::kJson, tr("JSON (metadata + arrays)")},
      {ex::Format::kCia402, tr("CiA 402 position table (CSP / IP, INT32)")},
      {ex::Format::kGalil, tr("Galil contour mode (CM / DT / CD)")},
      {ex::Format::kPvt, tr("PVT table (position, velocity, time)")},
      {ex::Format::kPmac, tr("Delta Tau PMAC PVT program")},
      {ex::Format::kLinuxCnc, tr("LinuxCNC halstreamer rows")},
      {ex::Format::kCHeader, tr("C header (firmware array)")},
      {ex::Format::kMat, tr("MATLAB .mat v5 (every series)")}};
  for (const auto& [f, label] : formats) format_->addItem(label, static_cast<int>(f));
  signal_ = new QComboBox(this);
  if (presenter_->isArm()) {
    signal_->addItem(tr("motor angle n·θ"), static_cast<int>(ex::SignalKind::kMotor));
    signal_->addItem(tr("hub angle θ"), static_cast<int>(ex::SignalKind::kTaught));
    signal_->addItem(tr("tip target W/l"), static_cast<int>(ex::SignalKind::kObjective));
  } else {
    signal_->addItem(tr("taught data u"), static_cast<int>(ex::SignalKind::kTaught));
    signal_->addItem(tr("objective r"), static_cast<int>(ex::SignalKind::kObjective));
  }
  unit_ = new QComboBox(this);
  for (ex::Unit u : {ex::Unit::kRad, ex::Unit::kDeg, ex::Unit::kMm, ex::Unit::kCounts}) {
    unit_->addItem(QString::fromLatin1(ex::unitName(u).data()), static_cast<int>(u));
  }
  // The ranges are the core's (ExportParams::validate), so a field cannot hold a refused value.
  counts_ = number(this, 1, 1e9, 0, tr(" counts/rev"), tr("Encoder counts per revolution"));
  gear_ = number(this, 1e-6, 1e6, 6, QString(),
                 tr("Encoder revolutions per revolution of the exported angle"));
  radius_ = number(this, 1e-6, 100, 6, tr(" m"), tr("Pulley radius, for mm (arc length)"));
  invert_ = new QCheckBox(tr("Invert sign (export −θ)"), this);
  cycle_ = number(this, 0, 1000, 4, tr(" ms"),
                  tr("Controller cycle; 0 = the servo period T (no resampling)"));
  cycle_->setSpecialValueText(tr("T (no resampling)"));
  galil_tm_ = number(this, 31.25, 20000, 2, tr(" µs"), tr("Galil servo sample time TM"));
  galil_set_tm_ = new QCheckBox(tr("Galil program sets TM (else checks _TM)"), this);
  relative_ = new QCheckBox(tr("CiA 402 targets relative to the start"), this);
  cia_exponent_ = new QSpinBox(this);
  cia_exponent_->setRange(-12, 0);
  cia_exponent_->setToolTip(tr("0x60C2:02; −3 (whole ms) is what most drives accept"));
  cia_velocity_ff_ = new QCheckBox(optionLabel("cia402.velocity_feedforward"), this);
  cia_velocity_scale_ =
      number(this, 1e-9, 1e9, 6, QString(), tr("Drive velocity units per count/s (0x60B1)"));
  cia_torque_ff_ = new QCheckBox(optionLabel("cia402.torque_feedforward"), this);
  cia_rated_torque_ = number(this, 0, 1e6, 4, tr(" N·m"), tr("Rated torque 0x6076 (0x60B2 in ‰)"));
  segment_ = number(this, 0.001, 4095, 3, tr(" ms"), tr("PVT / PMAC segment time"));
  pmac_time_base_ = new QComboBox(this);
  pmac_time_base_->addItem(tr("whole ms (PMAC, Turbo I42 = 1)"),
                           static_cast<int>(ex::PmacTimeBase::kWholeMs));
  pmac_time_base_->addItem(tr("0.25 µs (Turbo PMAC, I42 = 0)"),
                           static_cast<int>(ex::PmacTimeBase::kQuarterUs));
  preview_ = new QPlainTextEdit(this);
  preview_->setReadOnly(true);
  preview_->setLineWrapMode(QPlainTextEdit::NoWrap);
  preview_->setFont(QFontDatabase::systemFont(QFontDatabase::FixedFont));
  status_icon_ = new QLabel(this);
  status_icon_->setObjectName(QStringLiteral("exportStatusIcon"));
  totals_ = new QLabel(this);
  totals_->setWordWrap(true);
  totals_->setTextInteractionFlags(Qt::TextSelectableByMouse);
}

QFormLayout* ExportDialog::buildForm() {
  auto* form = new QFormLayout;
  auto row = [&](std::string_view key, QWidget* field) {
    form->addRow(optionLabel(key) + QLatin1Char(':'), field);
  };
  row("format", format_);
  row("signal", signal_);
  row("unit", unit_);
  row("counts_per_rev", counts_);
  row("gear_ratio", gear_);
  row("pulley_radius", radius_);
  form->addRow(QString(), invert_);
  row("cycle", cycle_);
  row("galil.tm_us", galil_tm_);
  form->addRow(QString(), galil_set_tm_);
  form->addRow(QString(), relative_);
  row("cia402.exponent", cia_exponent_);
  form->addRow(QString(), cia_velocity_ff_);
  row("cia402.velocity_scale", cia_velocity_scale_);
  form->addRow(QString(), cia_torque_ff_);
  row("cia402.rated_torque", cia_rated_torque_);
  row("pvt.segment_time", segment_);
  row("pvt.pmac_time_base", pmac_time_base_);
  return form;
}

void ExportDialog::loadParams(const ex::ExportParams& p) {
  format_->setCurrentIndex(format_->findData(static_cast<int>(p.format)));
  signal_->setCurrentIndex(std::max(0, signal_->findData(static_cast<int>(p.signal))));
  unit_->setCurrentIndex(unit_->findData(static_cast<int>(p.unit)));
  counts_->setValue(p.counts_per_rev);
  gear_->setValue(p.gear_ratio);
  radius_->setValue(p.pulley_radius);
  invert_->setChecked(p.invert);
  cycle_->setValue(p.cycle ? *p.cycle * 1e3 : 0.0);
  galil_tm_->setValue(p.galil.tm_us.value_or(1000.0));
  galil_set_tm_->setChecked(p.galil.set_tm);
  relative_->setChecked(p.cia402.relative);
  cia_exponent_->setValue(p.cia402.exponent);
  cia_velocity_ff_->setChecked(p.cia402.velocity_feedforward);
  cia_velocity_scale_->setValue(p.cia402.velocity_scale);
  cia_torque_ff_->setChecked(p.cia402.torque_feedforward);
  cia_rated_torque_->setValue(p.cia402.rated_torque);
  segment_->setValue(p.pvt.segment_time * 1e3);
  pmac_time_base_->setCurrentIndex(
      pmac_time_base_->findData(static_cast<int>(p.pvt.pmac_time_base)));
}

void ExportDialog::connectFields() {
  connect(cia_exponent_, &QSpinBox::valueChanged, this, &ExportDialog::pushParams);
  for (QComboBox* c : {format_, signal_, unit_, pmac_time_base_}) {
    connect(c, &QComboBox::currentIndexChanged, this, &ExportDialog::pushParams);
  }
  for (QDoubleSpinBox* s : {counts_, gear_, radius_, cycle_, galil_tm_, segment_,
                            cia_velocity_scale_, cia_rated_torque_}) {
    connect(s, &QDoubleSpinBox::valueChanged, this, &ExportDialog::pushParams);
  }
  for (QCheckBox* c : {invert_, relative_, galil_set_tm_, cia_velocity_ff_, cia_torque_ff_}) {
    connect(c, &QCheckBox::toggled, this, &ExportDialog::pushParams);
  }
}

QString ExportDialog::optionLabel(std::string_view key) {
  return ExportPresenter::optionLabel(key);
}

void ExportDialog::pushParams() {
  ex::ExportParams p = presenter_->params();
  p.format = static_cast<ex::Format>(format_->currentData().toInt());
  p.signal = static_cast<ex::SignalKind>(signal_->currentData().toInt());
  p.unit = static_cast<ex::Unit>(unit_->currentData().toInt());
  p.counts_per_rev = counts_->value();
  p.gear_ratio = gear_->value();
  p.pulley_radius = radius_->value();
  p.invert = invert_->isChecked();
  p.cycle = cycle_->value() > 0 ? std::optional<double>(cycle_->value() * 1e-3) : std::nullopt;
  p.galil.tm_us = galil_tm_->value();
  p.galil.set_tm = galil_set_tm_->isChecked();
  p.cia402.relative = relative_->isChecked();
  p.cia402.exponent = cia_exponent_->value();
  p.cia402.velocity_feedforward = cia_velocity_ff_->isChecked();
  p.cia402.velocity_scale = cia_velocity_scale_->value();
  p.cia402.torque_feedforward = cia_torque_ff_->isChecked() && !presenter_->isArm();
  p.cia402.rated_torque = cia_rated_torque_->value();
  p.pvt.segment_time = segment_->value() * 1e-3;
  p.pvt.pmac_time_base = static_cast<ex::PmacTimeBase>(pmac_time_base_->currentData().toInt());
  // CiA 402 and Galil write integer encoder counts: the unit is counts, not a choice.
  if (p.needsCounts() && p.unit != ex::Unit::kCounts) {
    const QSignalBlocker block(unit_);
    unit_->setCurrentIndex(unit_->findData(static_cast<int>(ex::Unit::kCounts)));
    p.unit = ex::Unit::kCounts;
  }
  unit_->setEnabled(!p.needsCounts());
  unit_->setToolTip(p.needsCounts() ? tr("This format writes integer encoder counts") : QString());
  const bool counts = p.unit == ex::Unit::kCounts;
  counts_->setEnabled(counts);
  gear_->setEnabled(counts);
  radius_->setEnabled(p.unit == ex::Unit::kMm);
  const bool cia = p.format == ex::Format::kCia402;
  galil_tm_->setEnabled(p.format == ex::Format::kGalil);
  galil_set_tm_->setEnabled(p.format == ex::Format::kGalil);
  relative_->setEnabled(cia);
  cia_exponent_->setEnabled(cia);
  cia_velocity_ff_->setEnabled(cia);
  cia_velocity_scale_->setEnabled(cia && p.cia402.velocity_feedforward);
  cia_torque_ff_->setEnabled(cia && !presenter_->isArm());  // the arm has no torque series
  cia_rated_torque_->setEnabled(cia && p.cia402.torque_feedforward);
  pmac_time_base_->setEnabled(p.format == ex::Format::kPmac);
  segment_->setEnabled(p.format == ex::Format::kPvt || p.format == ex::Format::kPmac);
  presenter_->setParams(p);
}

void ExportDialog::showPreview() {
  const ExportPreview& p = presenter_->preview();
  preview_->setPlainText(p.text);
  totals_->setText(p.error.isEmpty() ? p.totals : tr("Cannot export: %1").arg(p.error));
  // A style icon, not an emoji a laptop's fonts may lack.
  const bool show_icon = !p.error.isEmpty() || p.warned;
  status_icon_->setVisible(show_icon);
  if (show_icon) {
    const int size = style()->pixelMetric(QStyle::PM_SmallIconSize, nullptr, this);
    status_icon_->setPixmap(style()
                                ->standardIcon(p.error.isEmpty() ? QStyle::SP_MessageBoxWarning
                                                                 : QStyle::SP_MessageBoxCritical,
                                               nullptr, this)
                                .pixmap(size, size));
  }
  export_->setEnabled(p.error.isEmpty());
}

QString ExportDialog::previewText() const { return preview_->toPlainText(); }
QString ExportDialog::totalsText() const { return totals_->text(); }

}  // namespace flexteach::ui
