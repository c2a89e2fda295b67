#pragma once
// State of Run → Excitation…: the design inputs (the project's `excitation` section, or its
// defaults, with the model's default band), the design itself (pipeline::runExcitation on a
// snapshot of the project, off the GUI thread, a superseded result dropped), saving it to the
// experiment log as a run of kind "excitation" and its taught data for the Export dialog.

#include <functional>
#include <memory>

#include <QObject>
#include <QString>

#include "flexteach/io/export/export_data.hpp"
#include "flexteach/pipeline/excitation_run.hpp"
#include "flexteach/ui/presenters/background_job.hpp"

namespace flexteach::ui {

class ExperimentsPresenter;
class ProjectDocument;

class ExcitationPresenter : public QObject {
  Q_OBJECT
 public:
  ExcitationPresenter(ProjectDocument* document, ExperimentsPresenter* experiments,
                      QObject* parent = nullptr);

  // The dialog's starting values: the project's section (or the defaults) with the band
  // resolved to the model's default band; kInvalidArgument for a non-belt project.
  [[nodiscard]] Result<pipeline::ExcitationOptions> initialOptions() const;
  [[nodiscard]] Result<excitation::Band> defaultBand() const;

  void design(const pipeline::ExcitationOptions& options);
  [[nodiscard]] bool isBusy() const { return job_.isBusy(); }
  [[nodiscard]] const std::shared_ptr<const pipeline::ExcitationRun>& result() const {
    return result_;
  }

  // Stores the design as a run of kind "excitation": ExperimentsPresenter::runSaved(id).
  bool saveToLog();
  // The design's taught data for the Export dialog (empty function without a design).
  using ExportSource =
      std::function<Result<io::exporting::ExportData>(io::exporting::SignalKind signal)>;
  [[nodiscard]] ExportSource exportSource() const;
  [[nodiscard]] QString exportName() const;

 signals:
  void busyChanged(bool busy);
  void finished();  // result() holds the new design
  void failed(const QString& message);

 private:
  ProjectDocument* document_;
  ExperimentsPresenter* experiments_;
  BackgroundJob job_;
  std::shared_ptr<const pipeline::ExcitationRun> result_;
};

}  // namespace flexteach::ui
