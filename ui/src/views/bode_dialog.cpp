#include "flexteach/ui/views/bode_dialog.hpp"

#include <QHBoxLayout>
#include <QLabel>
#include <QPushButton>
#include <QVBoxLayout>

#include "flexteach/ui/plot/plot_panel.hpp"
#include "flexteach/ui/presenters/bode_presenter.hpp"

namespace flexteach::ui {

BodeDialog::BodeDialog(BodePresenter* presenter, QWidget* parent)
    : QDialog(parent),
      presenter_(presenter),
      plot_(new PlotPanel(this)),
      summary_(new QLabel(this)) {
  setObjectName(QStringLiteral("bodeDialog"));
  setWindowTitle(tr("Bode Plot of the Model"));
  plot_->setObjectName(QStringLiteral("bodePlot"));
  summary_->setWordWrap(true);
  summary_->setTextInteractionFlags(Qt::TextSelectableByMouse);
  summary_->setMinimumHeight(2 * summary_->fontMetrics().lineSpacing());
  summary_->setText(tr("Computing…"));
  auto* close = new QPushButton(tr("Close"), this);
  auto* buttons = new QHBoxLayout;
  buttons->addStretch(1);
  buttons->addWidget(close);
  auto* layout = new QVBoxLayout(this);
  layout->addWidget(plot_, 1);
  layout->addWidget(summary_);
  layout->addLayout(buttons);
  resize(1100, 720);
  connect(close, &QPushButton::clicked, this, &QDialog::close);
  connect(presenter_, &BodePresenter::finished, this, &BodeDialog::showResult);
  connect(presenter_, &BodePresenter::failed, this, [this](const QString& m) {
    plot_->clear();
    summary_->setText(tr("No Bode plot: %1").arg(m));
  });
  if (presenter_->result()) showResult();
}

void BodeDialog::showResult() {
  plot_->setSpec(bodePlotSpec(*presenter_->result()));
  summary_->setText(presenter_->result()->summary);
}

QString BodeDialog::summaryText() const { return summary_->text(); }

}  // namespace flexteach::ui
