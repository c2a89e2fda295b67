#include "flexteach/ui/presenters/identify_presenter.hpp"

#include <QFileInfo>
#include <QFuture>
#include <QtConcurrent/QtConcurrentRun>

#include "flexteach/ui/presenters/project_document.hpp"

namespace flexteach::ui {

IdentifyPresenter::IdentifyPresenter(ProjectDocument* document, QObject* parent)
    : QObject(parent), document_(document) {}

IdentifyPresenter::~IdentifyPresenter() {
  if (cancel_) cancel_->store(true);  // the worker stops soon; its result is dropped
}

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
  if (cancel_) cancel_->store(true);
  cancel_ = std::make_shared<std::atomic<bool>>(false);
  const quint64 generation = ++generation_;
  if (!busy_) {
    busy_ = true;
    emit busyChanged(true);
  }
  pipeline::IdentifyModelOptions options;
  options.free = free;
  const std::string name = source_name_.toStdString();
  QFuture<Result<pipeline::ModelIdentification>> future =
      QtConcurrent::run([project = document_->project(), table = *table_, columns, name, options,
                         cancel = cancel_]() mutable {
        options.cancel = cancel.get();
        return pipeline::identifyModel(project, table, columns, name, options);
      });
  future.then(this, [this, generation](Result<pipeline::ModelIdentification> r) {
    if (generation != generation_) return;  // a newer fit replaced this one
    busy_ = false;
    emit busyChanged(false);
    if (!r) {
      if (r.error().code == ErrorCode::kCancelled) {
        emit cancelled();
      } else {
        emit failed(QString::fromStdString(r.error().message));
      }
      return;
    }
    result_ = std::move(*r);
    emit finished();
  });
}

void IdentifyPresenter::cancel() {
  if (cancel_) cancel_->store(true);
}

bool IdentifyPresenter::applyIdentified() {
  if (!result_ || document_->kind() != io::ProjectKind::kBelt) return false;
  std::vector<std::pair<std::string, double>> edits;
  for (const auto& p : result_->fit.identified) {
    edits.emplace_back("drive." + std::string(identification::beltParamName(p.param)), p.value);
  }
  document_->setParameters(
      edits, tr("Use Identified Model (%1)").arg(QString::fromStdString(result_->source)));
  return true;
}

}  // namespace flexteach::ui
