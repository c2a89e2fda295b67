#include "flexteach/ui/presenters/project_document.hpp"

#include <QFileInfo>
#include <QStringList>
#include <QUndoCommand>
#include <algorithm>
#include <cmath>
#include <vector>

#include "flexteach/ui/params/param_table.hpp"

namespace flexteach::ui {

// One field edit, or several: an edit made while the project is invalid (a field in red) merges
// into the edit that made it invalid, so undo and redo step from valid state to valid state and
// never bring back a value the run refuses. Consecutive edits of one field in one session merge
// too (a drag, the wheel).
class SetParameterCommand : public QUndoCommand {
 public:
  struct Edit {
    std::string key;
    double before, after;
  };
  SetParameterCommand(ProjectDocument* doc, std::string key, double before, double after,
                      int session, bool follows_invalid)
      : doc_(doc), session_(session), follows_invalid_(follows_invalid) {
    edits_.push_back({std::move(key), before, after});
    updateText();
  }
  void undo() override {
    for (auto it = edits_.rbegin(); it != edits_.rend(); ++it) doc_->apply(it->key, it->before);
  }
  void redo() override {
    for (const Edit& e : edits_) doc_->apply(e.key, e.after);
  }
  [[nodiscard]] int id() const override { return 0x464c5854; }
  bool mergeWith(const QUndoCommand* other) override {
    const auto* o = dynamic_cast<const SetParameterCommand*>(other);
    if (!o || o->edits_.size() != 1) return false;
    const Edit& next = o->edits_.front();
    const bool same_gesture = edits_.size() == 1 && next.key == edits_.back().key &&
                              o->session_ == session_ && session_ >= 0;
    if (!same_gesture && !o->follows_invalid_) return false;
    auto it = std::find_if(edits_.begin(), edits_.end(),
                           [&](const Edit& e) { return e.key == next.key; });
    if (it == edits_.end()) {
      edits_.push_back(next);
    } else {
      it->after = next.after;
    }
    std::erase_if(edits_, [](const Edit& e) { return same(e.after, e.before); });
    session_ = o->session_;
    setObsolete(edits_.empty());
    updateText();
    return true;
  }
  static bool same(double a, double b) { return a == b || (std::isnan(a) && std::isnan(b)); }

 private:
  void updateText() {
    QStringList names;
    for (const Edit& e : edits_) {
      const ParamMeta* meta = findProjectParam(doc_->project(), e.key);
      names << (meta ? meta->name : QString::fromStdString(e.key));
    }
    setText(QStringLiteral("Change %1").arg(names.join(QStringLiteral(", "))));
  }

  ProjectDocument* doc_;
  std::vector<Edit> edits_;
  int session_;
  bool follows_invalid_;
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
  // Only the command that made the project invalid can be merged into (QUndoStack merges with
  // the command at the top, whose after-state is the current state).
  const bool follows_invalid =
      undo_.index() == undo_.count() && undo_.count() > 0 && !project_.validate().has_value();
  undo_.push(new SetParameterCommand(this, key, before, value, session, follows_invalid));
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
