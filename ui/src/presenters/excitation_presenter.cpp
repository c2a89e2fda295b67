#include "flexteach/ui/presenters/excitation_presenter.hpp"

#include "flexteach/belt/belt_model.hpp"
#include "flexteach/storage/records.hpp"
#include "flexteach/ui/presenters/experiments_presenter.hpp"
#include "flexteach/ui/presenters/project_document.hpp"

namespace flexteach::ui {

ExcitationPresenter::ExcitationPresenter(ProjectDocument* document,
                                         ExperimentsPresenter* experiments, QObject* parent)
    : QObject(parent),
      document_(document),
      experiments_(experiments),
      job_({[this](bool busy) { emit busyChanged(busy); },
            {},
            [this](const QString& message) { emit failed(message); }}) {}

Result<excitation::Band> ExcitationPresenter::defaultBand() const {
  const io::Project& p = document_->project();
  if (p.kind != io::ProjectKind::kBelt) {
    return fail(ErrorCode::kInvalidArgument,
                "the excitation is designed for belt projects (open a belt project or axis)");
  }
  auto model = belt::makeBeltModel(p.belt.drive);
  if (!model) return tl::unexpected(model.error());
  return excitation::defaultBand(*model, p.belt.motion.T);
}

Result<pipeline::ExcitationOptions> ExcitationPresenter::initialOptions() const {
  auto band = defaultBand();
  if (!band) return tl::unexpected(band.error());
  const io::ExcitationSection section =
      document_->project().belt.excitation.value_or(io::ExcitationSection{});
  pipeline::ExcitationOptions o;
  o.kind = section.kind;
  o.band = excitation::Band{section.f_low_hz > 0 ? section.f_low_hz : band->f_low_hz,
                            section.f_high_hz > 0 ? section.f_high_hz : band->f_high_hz};
  o.duration_s = section.duration_s;
  o.periods = section.periods;
  o.amplitude = section.amplitude;
  return o;
}

void ExcitationPresenter::design(const pipeline::ExcitationOptions& options) {
  job_.start<std::shared_ptr<const pipeline::ExcitationRun>>(
      this,
      [project = document_->project(), options](const std::atomic<bool>*, quint64)
          -> Result<std::shared_ptr<const pipeline::ExcitationRun>> {
        auto run = pipeline::runExcitation(project, options);
        if (!run) return tl::unexpected(run.error());
        return std::make_shared<const pipeline::ExcitationRun>(std::move(*run));
      },
      [this](std::shared_ptr<const pipeline::ExcitationRun> run) {
        result_ = std::move(run);
        emit finished();
      });
}

bool ExcitationPresenter::saveToLog() {
  if (!result_) return false;
  experiments_->saveRecord(pipeline::excitationRunRecord(result_->project, *result_));
  return true;
}

ExcitationPresenter::ExportSource ExcitationPresenter::exportSource() const {
  if (!result_) return {};
  return [run = result_](io::exporting::SignalKind signal) {
    return pipeline::excitationExportData(*run, signal);
  };
}

QString ExcitationPresenter::exportName() const {
  return result_ ? QString::fromStdString(result_->project.name) + QStringLiteral("-excitation")
                 : QString();
}

}  // namespace flexteach::ui
