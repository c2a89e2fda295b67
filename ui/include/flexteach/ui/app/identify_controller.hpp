#pragma once
// Run → Identify Model…: one IdentifyPresenter and its dialog (opened once, raised afterwards).

#include <QObject>
#include <QPointer>

class QWidget;

namespace flexteach::ui {

class IdentifyDialog;
class IdentifyPresenter;
class ProjectDocument;

class IdentifyController : public QObject {
  Q_OBJECT
 public:
  IdentifyController(QWidget* window, ProjectDocument* document);

  IdentifyDialog* showDialog();
  [[nodiscard]] IdentifyPresenter* presenter() const { return presenter_; }

 signals:
  void message(const QString& text);

 private:
  QWidget* window_;
  IdentifyPresenter* presenter_;
  QPointer<IdentifyDialog> dialog_;
};

}  // namespace flexteach::ui
