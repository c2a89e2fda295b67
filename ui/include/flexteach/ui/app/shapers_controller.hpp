#pragma once
// Run → Compare Input Shapers…: runs pipeline::compareShapers on the project on screen off the
// GUI thread and shows the table (copyable) and the robustness curves in a dialog; Save to Log
// stores the comparison (kind "shapers") through the experiment log's presenter.

#include <QObject>

#include "flexteach/common/error.hpp"
#include "flexteach/pipeline/compare_shapers.hpp"

class QWidget;

namespace flexteach::ui {

class ExperimentsPresenter;
class ProjectDocument;

class ShapersController : public QObject {
  Q_OBJECT
 public:
  ShapersController(QWidget* window, ProjectDocument* document,
                    ExperimentsPresenter* experiments = nullptr);

  void showDialog();  // starts the study; the dialog opens when it is done
  [[nodiscard]] bool isBusy() const { return busy_; }

 signals:
  void message(const QString& text);
  void finished(bool ok);  // the study is done (ok: the table is shown)

 private:
  QWidget* window_;
  ProjectDocument* document_;
  ExperimentsPresenter* experiments_;
  bool busy_ = false;
};

}  // namespace flexteach::ui
