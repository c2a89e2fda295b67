#pragma once
// Experiments → Frequency Response of Selected Run: reads the selected excitation run and its
// latest measurement through the ExperimentsPresenter, then one FrfPresenter and its dialog.

#include <QObject>
#include <QPointer>

class QWidget;

namespace flexteach::ui {

class ExperimentsPresenter;
class FrfDialog;
class FrfPresenter;
class ProjectDocument;

class FrfController : public QObject {
  Q_OBJECT
 public:
  FrfController(QWidget* window, ProjectDocument* document, ExperimentsPresenter* experiments);

  // Loads the run and its latest measurement; the dialog opens when they arrive.
  void showRun(qint64 run_id);
  FrfDialog* showDialog();
  [[nodiscard]] FrfPresenter* presenter() const { return presenter_; }

 signals:
  void message(const QString& text);

 private:
  QWidget* window_;
  ExperimentsPresenter* experiments_;
  FrfPresenter* presenter_;
  QPointer<FrfDialog> dialog_;
  qint64 wanted_ = 0;  // the run asked for (another caller's load is not ours)
};

}  // namespace flexteach::ui
