#pragma once
// Run → Compare Trapezoid / S-curve…: one presenter and one dialog (opened once, raised
// afterwards; the first opening starts a comparison), Save to Log through the experiment log's
// presenter.

#include <QObject>
#include <QPointer>

class QWidget;

namespace flexteach::ui {

class ExperimentsPresenter;
class ProfileCompareDialog;
class ProfileComparePresenter;
class ProjectDocument;

class ProfileCompareController : public QObject {
  Q_OBJECT
 public:
  ProfileCompareController(QWidget* window, ProjectDocument* document,
                           ExperimentsPresenter* experiments);

  ProfileCompareDialog* showDialog();
  [[nodiscard]] ProfileComparePresenter* presenter() const { return presenter_; }

 signals:
  void message(const QString& text);

 private:
  QWidget* window_;
  ExperimentsPresenter* experiments_;
  ProfileComparePresenter* presenter_;
  QPointer<ProfileCompareDialog> dialog_;
};

}  // namespace flexteach::ui
