#pragma once
// Run → Tune γ… and Run → Robustness…: one StudyPresenter for both, a dialog for each (opened
// once, raised afterwards), and "Save to Log" through the experiment log's presenter.

#include <QObject>
#include <QPointer>

class QWidget;

namespace flexteach::ui {

class ExperimentsPresenter;
class ProjectDocument;
class StudyDialog;
class StudyPresenter;

class StudyController : public QObject {
  Q_OBJECT
 public:
  StudyController(QWidget* window, ProjectDocument* document, ExperimentsPresenter* experiments);

  StudyDialog* showTune();
  StudyDialog* showRobustness();
  [[nodiscard]] StudyPresenter* presenter() const { return presenter_; }

 signals:
  void message(const QString& text);

 private:
  StudyDialog* show(QPointer<StudyDialog>& slot, bool tune);

  QWidget* window_;
  ProjectDocument* document_;
  ExperimentsPresenter* experiments_;
  StudyPresenter* presenter_;
  QPointer<StudyDialog> tune_, robustness_;
};

}  // namespace flexteach::ui
