#pragma once
// State of View → Bode: the open project's model Bode plot (bode_view_model.hpp), recomputed off
// the GUI thread on a snapshot of the project whenever refresh() is called (the controller calls
// it on every edit while the dialog is open); a result of a superseded computation is dropped.

#include <optional>

#include <QObject>
#include <QString>

#include "flexteach/ui/presenters/background_job.hpp"
#include "flexteach/ui/presenters/bode_view_model.hpp"

namespace flexteach::ui {

class ProjectDocument;

class BodePresenter : public QObject {
  Q_OBJECT
 public:
  explicit BodePresenter(ProjectDocument* document, QObject* parent = nullptr);

  void refresh();
  [[nodiscard]] bool isBusy() const { return job_.isBusy(); }
  [[nodiscard]] const std::optional<BodeData>& result() const { return result_; }
  [[nodiscard]] const QString& problem() const { return problem_; }  // the last failure, or ""

 signals:
  void busyChanged(bool busy);
  void finished();  // result() holds the new plot
  void failed(const QString& message);

 private:
  ProjectDocument* document_;
  BackgroundJob job_;
  std::optional<BodeData> result_;
  QString problem_;
};

}  // namespace flexteach::ui
