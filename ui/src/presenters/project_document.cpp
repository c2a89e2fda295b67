#include "flexteach/ui/presenters/project_document.hpp"

#include <QFileInfo>
#include <QUndoCommand>
#include <cmath>

#include "flexteach/ui/params/param_table.hpp"

namespace flexteach::ui {

// One field edit. Merges with the next edit of the same field in the same session.
class SetParameterCommand : public QUndoCommand {
 public:
  SetParameterCommand(ProjectDocument* doc, std::string key, double before, double after,
                      int session)
      : doc_(doc), key_(std::move(key)), before_(before), after_(after), session_(session) {
    const ParamMeta* meta = findProjectParam(doc->project(), key_);
    setText(QStringLiteral("Change %1").arg(meta ? meta->name : QString::fromStdString(key_)));
  }
  void undo() override { doc_->apply(key_, before_); }
  void redo() override { doc_->apply(key_, after_); }
  [[nodiscard]] int id() const override { return 0x464c5854; }
  bool mergeWith(const QUndoCommand* other) override {
    const auto* o = dynamic_cast<const SetParameterCommand*>(other);
    if (!o || o->key_ != key_ || o->session_ != session_ || session_ < 0) return false;
    after_ = o->after_;
    setObsolete(same(after_, before_));
    return true;
  }
  static bool same(double a, double b) { return a == b || (std::isnan(a) && std::isnan(b)); }

 private:
  ProjectDocument* doc_;
  std::string key_;
  double before_, after_;
  int session_;
};

ProjectDocument::ProjectDocument(QObject* parent)
    : QObject(parent), project_(io::defaultProject()) {
  connect(&undo_, &QUndoStack::cleanChanged, this, &ProjectDocument::stateChanged);
}

QString ProjectDocument::displayName() const {
  if (!project_.name.empty()) return QString::fromStdString(project_.name);
  return path_.isEmpty() ? tr("Untitled") : QFileInfo(path_).completeBaseName();
}

double ProjectDocument::value(const std::string& key) const { return paramValue(project_, key); }

void ProjectDocument::setParameter(const std::string& key, double value, int session) {
  if (!findProjectParam(project_, key)) return;
  const double before = paramValue(project_, key);
  if (SetParameterCommand::same(before, value)) return;
  undo_.push(new SetParameterCommand(this, key, before, value, session));
}

void ProjectDocument::setParameters(const std::vector<std::pair<std::string, double>>& edits,
                                    const QString& text) {
  std::vector<std::pair<std::string, double>> changed;
  for (const auto& [key, value] : edits) {
    if (findProjectParam(project_, key) &&
        !SetParameterCommand::same(paramValue(project_, key), value)) {
      changed.emplace_back(key, value);
    }
  }
  if (changed.empty()) return;
  undo_.beginMacro(text);
  for (const auto& [key, value] : changed) setParameter(key, value, -1);  // -1: never merged
  undo_.endMacro();
}

void ProjectDocument::apply(const std::string& key, double value) {
  if (!setParamValue(project_, key, value)) return;
  if (auto field = splitAxisKey(key); field && project_.kind == io::ProjectKind::kMulti) {
    setActiveAxis(field->axis);  // undo and redo show the axis they change
  }
  emit parameterChanged(QString::fromStdString(key));
  emit valuesChanged();
}

io::ProjectKind ProjectDocument::editKind() const {
  return project_.kind == io::ProjectKind::kMulti ? axisEditKind(project_, active_axis_)
                                                  : project_.kind;
}

std::string ProjectDocument::keyPrefix() const {
  return project_.kind == io::ProjectKind::kMulti ? axisKeyPrefix(active_axis_) : std::string();
}

void ProjectDocument::setActiveAxis(std::size_t axis) {
  if (project_.kind != io::ProjectKind::kMulti || axis >= project_.multi.axes.size() ||
      axis == active_axis_) {
    return;
  }
  active_axis_ = axis;
  emit activeAxisChanged();
}

void ProjectDocument::reset(io::Project project, const QString& path) {
  project_ = std::move(project);
  path_ = path;
  active_axis_ = 0;
  undo_.clear();
  undo_.setClean();
  emit projectReset();
  emit valuesChanged();
  emit stateChanged();
}

void ProjectDocument::linkFile(const QString& path) {
  path_ = path;
  undo_.setClean();
  emit stateChanged();
}

Result<void> ProjectDocument::open(const QString& path) {
  auto loaded = io::loadProject(path.toStdString());
  if (!loaded) return fail(loaded.error());
  reset(std::move(*loaded), path);
  return {};
}

Result<void> ProjectDocument::saveAs(const QString& path) {
  if (auto r = io::saveProject(project_, path.toStdString()); !r) return r;
  path_ = path;
  undo_.setClean();
  emit stateChanged();
  return {};
}

Result<void> ProjectDocument::save() {
  if (path_.isEmpty()) return fail(ErrorCode::kIo, "the project has no file yet (use Save As)");
  return saveAs(path_);
}

}  // namespace flexteach::ui
