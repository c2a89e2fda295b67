#pragma once
// Run → Compare Input Shapers…: the ShaperComparePresenter runs pipeline::compareShapers on the
// project on screen off the GUI thread; this shows the table (copyable) and the robustness curves
// in a dialog; Save to Log stores the comparison (kind "shapers") through the experiment log's
// presenter.

#include <QObject>
#include <QString>

class QWidget;

namespace flexteach::ui {

class ExperimentsPresenter;
class ProjectDocument;
class ShaperComparePresenter;

class ShapersController : public QObject {
  Q_OBJECT
 public:
  ShapersController(QWidget* window, ProjectDocument* document,
                    ExperimentsPresenter* experiments = nullptr);

  void showDialog();  // starts the study; the dialog opens when it is done
  [[nodiscard]] bool isBusy() const;
  [[nodiscard]] ShaperComparePresenter* presenter() const { return presenter_; }

 signals:
  void message(const QString& text);
  void finished(bool ok);  // the study is done (ok: the table is shown)

 private:
  void showResult();  // the presenter's latest comparison in a new dialog

  QWidget* window_;
  ProjectDocument* document_;
  ExperimentsPresenter* experiments_;
  ShaperComparePresenter* presenter_;
};

}  // namespace flexteach::ui
