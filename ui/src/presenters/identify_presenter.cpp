#include "flexteach/ui/presenters/identify_presenter.hpp"

#include <QFileInfo>

#include "flexteach/ui/presenters/project_document.hpp"
#include "identified_edits.hpp"

namespace flexteach::ui {

IdentifyPresenter::IdentifyPresenter(ProjectDocument* document, QObject* parent)
    : QObject(parent),
      document_(document),
      job_({[this](bool busy) { emit busyChanged(busy); }, [this] { emit cancelled(); },
            [this](const QString& message) { emit failed(message); }}) {}

bool IdentifyPresenter::loadLog(const QString& path) {
  auto table = io::readLog(path.toStdString());
  if (!table) {
    emit failed(QString::fromStdString(table.error().message));
    return false;
  }
  table_ = std::move(*table);
  path_ = path;
  source_name_ = QFileInfo(path).fileName();
  guess_ = pipeline::guessIdentifyColumns(*table_);
  emit logLoaded();
  return true;
}

bool IdentifyPresenter::loadMeasurement(const storage::MeasurementRecord& m) {
  io::LogTable table;
  bool has_t = false, has_channel = false;
  // Named as the column guess recognises them; the units are SI already.
  const std::pair<const char*, const char*> kColumns[] = {
      {"t", "time"}, {"motor_pos", "motor"}, {"load_pos", "load"}};
  for (const auto& [series, column] : kColumns) {
    for (const auto& s : m.series) {
      if (s.name != series) continue;
      table.columns.push_back({column, s.unit, s.values});
      (std::string(series) == "t" ? has_t : has_channel) = true;
    }
  }
  if (!has_t || !has_channel) {
    emit failed(tr("Measurement #%1 has no time or no motor/load series to fit.").arg(m.id));
    return false;
  }
  table_ = std::move(table);
  path_ = tr("measurement #%1 of run #%2 (%3)")
              .arg(m.id)
              .arg(m.run_id)
              .arg(QString::fromStdString(m.source_name));
  source_name_ = path_;
  guess_ = pipeline::guessIdentifyColumns(*table_);
  emit logLoaded();
  return true;
}

QStringList IdentifyPresenter::columnLabels() const {
  QStringList out;
  if (!table_) return out;
  for (const auto& c : table_->columns) {
    QString label = QString::fromStdString(c.name);
    if (!c.unit.empty()) label += QStringLiteral(" [%1]").arg(QString::fromStdString(c.unit));
    if (c.time_column && c.sample_time_s > 0.0) {  // several time bases (TwinCAT Scope)
      label += QStringLiteral(" · %1 ms").arg(c.sample_time_s * 1e3, 0, 'g', 6);
    }
    out << label;
  }
  return out;
}

void IdentifyPresenter::run(const pipeline::IdentifyColumns& columns,
                            const std::vector<identification::BeltParam>& free) {
  if (document_->kind() != io::ProjectKind::kBelt) {
    emit failed(tr("Model identification works on belt projects."));
    return;
  }
  if (!table_) {
    emit failed(tr("Choose a measured log first."));
    return;
  }
  pipeline::IdentifyModelOptions options;
  options.free = free;
  job_.start<pipeline::ModelIdentification>(
      this,
      [project = document_->project(), table = *table_, columns, name = source_name_.toStdString(),
       options](const std::atomic<bool>* cancel, quint64) mutable {
        options.cancel = cancel;
        return pipeline::identifyModel(project, table, columns, name, options);
      },
      [this](pipeline::ModelIdentification result) {
        result_ = std::move(result);
        emit finished();
      });
}

void IdentifyPresenter::cancel() { job_.cancel(); }

bool IdentifyPresenter::applyIdentified() {
  if (!result_ || document_->kind() != io::ProjectKind::kBelt) return false;
  document_->setParameters(
      identifiedEdits(result_->fit.identified),
      tr("Use Identified Model (%1)").arg(QString::fromStdString(result_->source)));
  return true;
}

}  // namespace flexteach::ui
