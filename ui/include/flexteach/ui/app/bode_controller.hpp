#pragma once
// View → Bode: one BodePresenter and its dialog (opened once, raised afterwards, non-modal); the
// plot follows every edit of the project while the dialog is open.

#include <QObject>
#include <QPointer>

class QWidget;

namespace flexteach::ui {

class BodeDialog;
class BodePresenter;
class ProjectDocument;

class BodeController : public QObject {
  Q_OBJECT
 public:
  BodeController(QWidget* window, ProjectDocument* document);

  BodeDialog* showDialog();
  [[nodiscard]] BodePresenter* presenter() const { return presenter_; }

 private:
  QWidget* window_;
  BodePresenter* presenter_;
  QPointer<BodeDialog> dialog_;
};

}  // namespace flexteach::ui
