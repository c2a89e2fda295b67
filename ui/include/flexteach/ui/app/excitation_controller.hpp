#pragma once
// Run → Excitation…: one ExcitationPresenter and its dialog (opened once, raised afterwards);
// Export… opens the Export dialog on the design's taught data, Save to Log stores it.

#include <QObject>
#include <QPointer>

class QWidget;

namespace flexteach::ui {

class ExcitationDialog;
class ExcitationPresenter;
class ExperimentsPresenter;
class ExportController;
class ProjectDocument;

class ExcitationController : public QObject {
  Q_OBJECT
 public:
  ExcitationController(QWidget* window, ProjectDocument* document,
                       ExperimentsPresenter* experiments, ExportController* exporter);

  ExcitationDialog* showDialog();
  [[nodiscard]] ExcitationPresenter* presenter() const { return presenter_; }

 signals:
  void message(const QString& text);

 private:
  QWidget* window_;
  ExportController* exporter_;
  ExcitationPresenter* presenter_;
  QPointer<ExcitationDialog> dialog_;
};

}  // namespace flexteach::ui
