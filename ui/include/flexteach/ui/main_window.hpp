#pragma once
// The commissioning window. It only assembles: the document, the run presenter and the file
// controller (state), and the parameter panel, plot panel and metrics view (passive views),
// connected by signals; menus are built in main_menus.cpp.

#include <memory>

#include <QList>
#include <QMainWindow>

#include "flexteach/io/project.hpp"
#include "flexteach/ui/presenters/run_presenter.hpp"

class QLabel;
class QMenu;
class QTimer;
class QProgressBar;
class QToolButton;
class QActionGroup;

namespace flexteach::ui {

class BodeController;
class ExcitationController;
class ExperimentsController;
class FrfController;
class ExportController;
class ShapersController;
class ProfileCompareController;
class StudyController;
class DockLayout;
class IdentifyController;
class FileController;
class MetricsView;
class ParameterPanel;
class PlotPanel;
class ProjectDocument;
class ReportController;

class MainWindow : public QMainWindow {
  Q_OBJECT
 public:
  // `database`: the experiment log to open (default: the remembered one, else the platform's).
  explicit MainWindow(io::Project project, QWidget* parent = nullptr,
                      RunFunction run = pipelineRunFunction(), const QString& database = {});
  ~MainWindow() override;

  [[nodiscard]] ProjectDocument* document() const { return document_; }
  [[nodiscard]] RunPresenter* runPresenter() const { return runner_; }
  [[nodiscard]] FileController* files() const { return files_; }
  [[nodiscard]] PlotPanel* plotPanel() const { return plot_; }
  [[nodiscard]] ParameterPanel* parameterPanel() const { return params_; }
  [[nodiscard]] MetricsView* metricsView() const { return metrics_; }
  [[nodiscard]] ExperimentsController* experiments() const { return experiments_; }
  [[nodiscard]] ExportController* exporter() const { return exporter_; }
  [[nodiscard]] ShapersController* shapers() const { return shapers_; }
  [[nodiscard]] ProfileCompareController* profiles() const { return profiles_; }
  [[nodiscard]] StudyController* studies() const { return studies_; }
  [[nodiscard]] IdentifyController* identify() const { return identify_; }
  [[nodiscard]] ReportController* reporter() const { return reporter_; }
  [[nodiscard]] BodeController* bode() const { return bode_; }
  [[nodiscard]] ExcitationController* excitation() const { return excitation_; }
  [[nodiscard]] FrfController* frf() const { return frf_; }
  [[nodiscard]] DockLayout* dockLayout() const { return dock_layout_; }
  [[nodiscard]] QString statusText() const;

  void copyMetrics();
  void exportPlots(const QString& format);  // "png" or "pdf", asks for the file

 protected:
  void closeEvent(QCloseEvent* event) override;

 private:
  void createDocksAndControllers(const QString& database);
  void createStatusBar();
  void connectDocument();
  void connectRunner();
  void connectMessages();
  void createMenus();  // File, Edit, View, Run, Experiments, Help
  void createFileMenu();
  void createEditMenu();
  void createViewMenu();
  void createRunMenu();
  void createHelpMenu();
  void rebuildRecentMenu();
  // Enables the belt-only studies for belt projects only (they explain why otherwise).
  void updateKindActions();
  void updateTitle();
  void showValues();
  void showBeltRun(const std::shared_ptr<const pipeline::BeltRun>& run);
  void showArmRun(const std::shared_ptr<const ArmRunResult>& run);
  void showMultiRun(const std::shared_ptr<const pipeline::MultiRun>& run);
  void showRunError(const QString& message, const QString& field);
  void showFieldErrors();
  void redrawLastRun();  // after the overlays changed
  void setBusy(bool busy);

  ProjectDocument* document_;
  RunPresenter* runner_;
  FileController* files_;
  PlotPanel* plot_;
  ParameterPanel* params_;
  MetricsView* metrics_;
  ExperimentsController* experiments_ = nullptr;
  ExportController* exporter_ = nullptr;
  ShapersController* shapers_ = nullptr;
  ProfileCompareController* profiles_ = nullptr;
  StudyController* studies_ = nullptr;
  IdentifyController* identify_ = nullptr;
  ReportController* reporter_ = nullptr;
  BodeController* bode_ = nullptr;
  ExcitationController* excitation_ = nullptr;
  FrfController* frf_ = nullptr;
  DockLayout* dock_layout_ = nullptr;
  QLabel* status_;
  QProgressBar* progress_;
  QToolButton* cancel_;
  QMenu* recent_menu_ = nullptr;
  QList<QAction*> belt_only_;      // Run menu: the studies that need a belt project
  QList<QAction*> per_belt_axis_;  // Tune, Robustness: a belt project or a multi's belt axis
  QList<QAction*> multi_only_;     // Search Safe γ
  QTimer* progress_timer_ = nullptr;
  bool fit_next_ = true;
};

}  // namespace flexteach::ui
