#include "flexteach/ui/main_window.hpp"

#include <QApplication>
#include <QClipboard>
#include <QCloseEvent>
#include <QDockWidget>
#include <QFileInfo>
#include <QLabel>
#include <QProgressBar>
#include <QSettings>
#include <QStatusBar>
#include <QTimer>
#include <QToolButton>

#include "flexteach/ui/app/bode_controller.hpp"
#include "flexteach/ui/app/dock_layout.hpp"
#include "flexteach/ui/app/excitation_controller.hpp"
#include "flexteach/ui/app/experiments_controller.hpp"
#include "flexteach/ui/app/export_controller.hpp"
#include "flexteach/ui/app/file_controller.hpp"
#include "flexteach/ui/app/frf_controller.hpp"
#include "flexteach/ui/app/identify_controller.hpp"
#include "flexteach/ui/app/profile_compare_controller.hpp"
#include "flexteach/ui/app/report_controller.hpp"
#include "flexteach/ui/app/shapers_controller.hpp"
#include "flexteach/ui/app/study_controller.hpp"
#include "flexteach/ui/params/param_table.hpp"
#include "flexteach/ui/plot/plot_panel.hpp"
#include "flexteach/ui/presenters/arm_view_model.hpp"
#include "flexteach/ui/presenters/belt_view_model.hpp"
#include "flexteach/ui/presenters/experiments_presenter.hpp"
#include "flexteach/ui/presenters/multi_view_model.hpp"
#include "flexteach/ui/presenters/project_document.hpp"
#include "flexteach/ui/views/metrics_view.hpp"
#include "flexteach/ui/views/parameter_panel.hpp"

namespace flexteach::ui {

MainWindow::MainWindow(io::Project project, QWidget* parent, RunFunction run,
                       const QString& database)
    : QMainWindow(parent),
      document_(new ProjectDocument(this)),
      runner_(new RunPresenter(std::move(run), this)),
      files_(new FileController(document_, this)),
      plot_(new PlotPanel(this)),
      params_(new ParameterPanel(this)),
      metrics_(new MetricsView(this)) {
  setObjectName(QStringLiteral("mainWindow"));
  setCentralWidget(plot_);
  createDocksAndControllers(database);
  createStatusBar();
  connectDocument();
  connectRunner();
  connectMessages();
  createMenus();
  QSettings settings;
  restoreGeometry(settings.value(QStringLiteral("window/geometry")).toByteArray());
  restoreState(settings.value(QStringLiteral("window/state")).toByteArray());
  if (!settings.contains(QStringLiteral("window/geometry"))) resize(1400, 900);
  dock_layout_->sync();
  document_->reset(std::move(project), QString());
}

// The docks around the plot, and the controllers of the menus' dialogs.
void MainWindow::createDocksAndControllers(const QString& database) {
  auto dock = [this](QWidget* w, const QString& title, const QString& name, Qt::DockWidgetArea a) {
    auto* d = new QDockWidget(title, this);
    d->setObjectName(name);
    d->setWidget(w);
    addDockWidget(a, d);
    return d;
  };
  auto* left =
      dock(params_, tr("Parameters"), QStringLiteral("parametersDock"), Qt::LeftDockWidgetArea);
  auto* right =
      dock(metrics_, tr("Metrics"), QStringLiteral("metricsDock"), Qt::RightDockWidgetArea);
  resizeDocks({left, right}, {340, 390}, Qt::Horizontal);
  experiments_ = new ExperimentsController(this, document_, runner_, database);
  resizeDocks({experiments_->dock()}, {190}, Qt::Vertical);
  dock_layout_ = new DockLayout(this, left, right, experiments_->dock());
  exporter_ = new ExportController(this, runner_, experiments_->presenter());
  shapers_ = new ShapersController(this, document_, experiments_->presenter());
  studies_ = new StudyController(this, document_, experiments_->presenter());
  profiles_ = new ProfileCompareController(this, document_, experiments_->presenter());
  identify_ = new IdentifyController(this, document_);
  bode_ = new BodeController(this, document_);
  excitation_ = new ExcitationController(this, document_, experiments_->presenter(), exporter_);
  frf_ = new FrfController(this, document_, experiments_->presenter());
  reporter_ = new ReportController(this, document_, runner_, experiments_->presenter(), exporter_);
  reporter_->setFrequencyResponse(frf_->presenter());
  connect(experiments_->presenter(), &ExperimentsPresenter::measurementLoaded, identify_,
          &IdentifyController::showMeasurement);
  connect(experiments_, &ExperimentsController::frequencyResponseRequested, frf_,
          &FrfController::showRun);
}

// Status text, the run's progress and its Cancel button.
void MainWindow::createStatusBar() {
  status_ = new QLabel(this);
  progress_ = new QProgressBar(this);
  progress_->setRange(0, 0);
  progress_->setMaximumWidth(120);
  progress_->hide();
  cancel_ = new QToolButton(this);
  cancel_->setText(tr("Cancel"));
  cancel_->setToolTip(tr("Stop the run (Esc)"));
  cancel_->hide();
  progress_timer_ = new QTimer(this);
  progress_timer_->setInterval(100);
  connect(progress_timer_, &QTimer::timeout, this, [this] {
    const double p = runner_->progress();
    progress_->setRange(0, p >= 0 ? 100 : 0);
    if (p >= 0) progress_->setValue(static_cast<int>(100 * p));
  });
  statusBar()->addWidget(status_, 1);
  statusBar()->addPermanentWidget(progress_);
  statusBar()->addPermanentWidget(cancel_);
}

// Parameter edits go to the document; its changes to the fields and to the runner.
void MainWindow::connectDocument() {
  connect(params_, &ParameterPanel::editRequested, document_,
          [this](const QString& key, double v, int session) {
            document_->setParameter(document_->keyPrefix() + key.toStdString(), v, session);
          });
  connect(params_, &ParameterPanel::axisSelected, document_,
          [this](int axis) { document_->setActiveAxis(static_cast<std::size_t>(axis)); });
  connect(document_, &ProjectDocument::activeAxisChanged, this, [this] {
    params_->setKind(document_->editKind());
    params_->setAxes(axisLabels(document_->project()), static_cast<int>(document_->activeAxis()));
    showValues();
    showFieldErrors();
  });
  connect(document_, &ProjectDocument::projectReset, this, [this] {
    params_->setKind(document_->editKind());
    params_->setAxes(axisLabels(document_->project()), 0);
    plot_->clear();  // the previous project's curves are not this one's
    metrics_->setReport({});
    // Nor its summary: say what is running until this project's first run arrives.
    status_->setText(tr("Computing “%1”…").arg(document_->displayName()));
    status_->setToolTip(QString());
    fit_next_ = true;
  });
  connect(document_, &ProjectDocument::valuesChanged, this, [this] {
    showValues();
    runner_->request(document_->project());
  });
  connect(document_, &ProjectDocument::stateChanged, this, &MainWindow::updateTitle);
}

void MainWindow::connectRunner() {
  connect(runner_, &RunPresenter::beltRunReady, this, &MainWindow::showBeltRun);
  connect(runner_, &RunPresenter::armRunReady, this, &MainWindow::showArmRun);
  connect(runner_, &RunPresenter::multiRunReady, this, &MainWindow::showMultiRun);
  connect(runner_, &RunPresenter::runFailed, this, &MainWindow::showRunError);
  connect(runner_, &RunPresenter::fieldErrorsChanged, this, &MainWindow::showFieldErrors);
  connect(runner_, &RunPresenter::busyChanged, this, &MainWindow::setBusy);
  connect(cancel_, &QToolButton::clicked, runner_, &RunPresenter::cancel);
  connect(metrics_, &MetricsView::copyRequested, this, &MainWindow::copyMetrics);
  connect(experiments_->presenter(), &ExperimentsPresenter::overlaysChanged, this,
          &MainWindow::redrawLastRun);
}

// Every controller's one-line messages go to the status bar for a few seconds.
void MainWindow::connectMessages() {
  auto show = [this](int ms) {
    return [this, ms](const QString& text) { statusBar()->showMessage(text, ms); };
  };
  connect(experiments_, &ExperimentsController::message, this, show(6000));
  connect(shapers_, &ShapersController::message, this, show(6000));
  connect(studies_, &StudyController::message, this, show(6000));
  connect(profiles_, &ProfileCompareController::message, this, show(6000));
  connect(frf_, &FrfController::message, this, show(6000));
  connect(excitation_, &ExcitationController::message, this, show(6000));
  connect(identify_, &IdentifyController::message, this, show(6000));
  connect(exporter_, &ExportController::message, this, show(8000));
  connect(reporter_, &ReportController::message, this, show(8000));
}

MainWindow::~MainWindow() = default;

void MainWindow::closeEvent(QCloseEvent* event) {
  if (!files_->maybeSave()) {
    event->ignore();
    return;
  }
  QSettings settings;
  settings.setValue(QStringLiteral("window/geometry"), saveGeometry());
  settings.setValue(QStringLiteral("window/state"), saveState());
  event->accept();
}

void MainWindow::updateTitle() {
  QString title = document_->displayName();
  if (!document_->filePath().isEmpty()) {
    title += QStringLiteral(" (%1)").arg(QFileInfo(document_->filePath()).fileName());
  }
  setWindowTitle(title + QStringLiteral("[*] — FlexTeach"));
  setWindowModified(document_->isModified());
}

void MainWindow::showValues() {
  const std::string prefix = document_->keyPrefix();
  for (const ParamMeta& meta : paramTable(document_->editKind())) {
    params_->setValue(meta.key, document_->value(prefix + meta.key));
  }
}

void MainWindow::redrawLastRun() {
  const RunOutcome& last = runner_->lastResult();
  if (last.belt) showBeltRun(last.belt);
  if (last.arm) showArmRun(last.arm);
  if (last.multi) showMultiRun(last.multi);
}

void MainWindow::showBeltRun(const std::shared_ptr<const pipeline::BeltRun>& run) {
  params_->setSectionNote(iltSection(), QString());
  PlotSpec spec = beltPlotSpec(*run);
  addOverlays(spec, experiments_->presenter()->overlays());
  plot_->setSpec(std::move(spec));
  if (fit_next_) plot_->resetView();
  fit_next_ = false;
  const MetricsReport report = beltMetricsReport(*run);
  metrics_->setReport(report);
  params_->setErrors({});
  status_->setText(report.summary);
  status_->setToolTip(report.summary);
}

void MainWindow::showArmRun(const std::shared_ptr<const ArmRunResult>& run) {
  PlotSpec spec = armPlotSpec(*run);
  addOverlays(spec, experiments_->presenter()->overlays());
  plot_->setSpec(std::move(spec));
  if (fit_next_) plot_->resetView();
  fit_next_ = false;
  const MetricsReport report = armMetricsReport(*run);
  metrics_->setReport(report);
  params_->setErrors({});
  params_->setSectionNote(iltSection(), armMethodNote(*run));
  status_->setText(report.summary);
}

void MainWindow::showMultiRun(const std::shared_ptr<const pipeline::MultiRun>& run) {
  params_->setSectionNote(iltSection(), QString());
  plot_->setSpec(multiPlotSpec(*run));
  if (fit_next_) plot_->resetView();
  fit_next_ = false;
  const MetricsReport report = multiMetricsReport(*run);
  metrics_->setReport(report);
  params_->setErrors({});
  status_->setText(report.summary);
}

void MainWindow::showRunError(const QString& message, const QString& field) {
  params_->setErrors(
      panelErrors({{field.toStdString(), message.toStdString()}}, document_->keyPrefix()));
  metrics_->setProblem(message);
  status_->setText(tr("Run failed: %1").arg(message));
}

void MainWindow::showFieldErrors() {
  const auto& errors = runner_->fieldErrors();
  params_->setErrors(panelErrors(errors, document_->keyPrefix()));
  if (errors.empty()) return;
  const QString message = QString::fromStdString(errors.begin()->second);
  metrics_->setProblem(message);
  status_->setText(tr("Invalid value: %1 — the plots show the last valid run").arg(message));
}

void MainWindow::setBusy(bool busy) {
  if (!busy) {
    progress_timer_->stop();
    progress_->hide();
    cancel_->hide();
    return;
  }
  // Only a run that takes a noticeable time shows the progress bar (no flicker while typing).
  QTimer::singleShot(300, this, [this] {
    const bool running = runner_->isBusy() && runner_->isRunning();
    progress_->setVisible(running);
    cancel_->setVisible(running);
    if (running) progress_timer_->start();
  });
}

QString MainWindow::statusText() const { return status_->text(); }

void MainWindow::copyMetrics() {
  QApplication::clipboard()->setText(metricsText(metrics_->report()));
  statusBar()->showMessage(tr("Metrics copied to the clipboard"), 3000);
}

}  // namespace flexteach::ui
