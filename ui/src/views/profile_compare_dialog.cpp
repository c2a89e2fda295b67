#include "flexteach/ui/views/profile_compare_dialog.hpp"

#include <QCheckBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QPushButton>

#include "flexteach/ui/presenters/profile_compare_presenter.hpp"
#include "flexteach/ui/presenters/profile_compare_view_model.hpp"
#include "flexteach/ui/views/number_spin_box.hpp"

namespace flexteach::ui {

ProfileCompareDialog::ProfileCompareDialog(ProfileComparePresenter* presenter, QWidget* parent)
    : ComparisonDialog(QStringLiteral("profileCompareDialog"), QStringLiteral("profilePlot"),
                       parent),
      presenter_(presenter) {
  setWindowTitle(tr("Trapezoid vs S-curve"));
  auto* settings = new QWidget;
  auto* row = new QHBoxLayout(settings);
  row->setContentsMargins(0, 0, 0, 0);
  auto_jerk_ = new QCheckBox(tr("Automatic jerk limit"), settings);
  auto_jerk_->setToolTip(
      tr("The project's j_max when it has one; otherwise a_max × the belt-mode frequency, so "
         "that each jerk phase lasts one period of the belt mode."));
  auto_jerk_->setChecked(true);
  j_max_ = new NumberSpinBox(settings);
  j_max_->setObjectName(QStringLiteral("jerkField"));
  j_max_->setRange(1.0, 1e12);
  j_max_->setValue(1e6);
  j_max_->setSuffix(QStringLiteral(" rad/s³"));
  j_max_->setEnabled(false);
  tolerance_ = new NumberSpinBox(settings);
  tolerance_->setRange(1e-12, 1.0);
  tolerance_->setValue(1e-4);
  tolerance_->setSuffix(QStringLiteral(" rad"));
  compare_ = new QPushButton(tr("Compare"), settings);
  compare_->setDefault(true);
  row->addWidget(auto_jerk_);
  row->addWidget(new QLabel(tr("j_max:"), settings));
  row->addWidget(j_max_);
  row->addSpacing(12);
  row->addWidget(new QLabel(tr("settling tolerance:"), settings));
  row->addWidget(tolerance_);
  row->addStretch(1);
  row->addWidget(compare_);
  setSettings(settings);

  apply_ = addAction(tr("Use S-curve"));
  apply_->setToolTip(tr("Set the project's jerk limit j_max to the compared S-curve's"));
  save_ = addAction(tr("Save to Log"));
  apply_->setEnabled(false);
  save_->setEnabled(false);

  connect(auto_jerk_, &QCheckBox::toggled, j_max_, [this](bool on) { j_max_->setEnabled(!on); });
  connect(compare_, &QPushButton::clicked, this, [this] { presenter_->run(params()); });
  connect(apply_, &QPushButton::clicked, this, [this] {
    if (presenter_->applySCurve()) setStatus(tr("The project's j_max is now the S-curve's."));
  });
  connect(save_, &QPushButton::clicked, this, &ProfileCompareDialog::saveRequested);
  connect(presenter_, &ProfileComparePresenter::busyChanged, this, [this](bool busy) {
    compare_->setEnabled(!busy);
    if (busy) setStatus(tr("Comparing…"));
  });
  connect(presenter_, &ProfileComparePresenter::finished, this, &ProfileCompareDialog::showResult);
  connect(presenter_, &ProfileComparePresenter::failed, this,
          [this](const QString& message) { setStatus(message); });
  if (presenter_->result()) showResult();
}

pipeline::ProfileComparisonParams ProfileCompareDialog::params() const {
  pipeline::ProfileComparisonParams p;
  if (!auto_jerk_->isChecked()) p.j_max = j_max_->value();
  p.tolerance = tolerance_->value();
  return p;
}

void ProfileCompareDialog::showResult() {
  const auto& r = presenter_->result();
  if (!r) return;
  showTable(profileTable(*r));
  showPlot(profileComparePlot(*r));
  if (auto_jerk_->isChecked() && r->params.j_max) j_max_->setValue(*r->params.j_max);
  apply_->setEnabled(true);
  save_->setEnabled(true);
  setStatus(tr("Compared on the project as it was when Compare was pressed."));
}

}  // namespace flexteach::ui
