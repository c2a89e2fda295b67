#pragma once
// Run → Identify Model…: one IdentifyPresenter and its dialog (opened once, raised afterwards).
// Experiments → Identify Model from Selected Run's Measurement… opens it on a stored measurement.

#include <QObject>
#include <QPointer>

#include "flexteach/storage/records.hpp"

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
  // The dialog with a measurement of the experiment log as the log to fit.
  IdentifyDialog* showMeasurement(const storage::MeasurementRecord& measurement);
  [[nodiscard]] IdentifyPresenter* presenter() const { return presenter_; }

 signals:
  void message(const QString& text);

 private:
  QWidget* window_;
  IdentifyPresenter* presenter_;
  QPointer<IdentifyDialog> dialog_;
};

}  // namespace flexteach::ui
