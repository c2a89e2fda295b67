#pragma once
// The open project: its value, file, modified state and undo stack. Every parameter edit is a
// QUndoCommand; consecutive edits of one field in one editing session (a spin-box drag, the
// wheel, a held arrow key) merge into one undo step. No widgets here: the views talk to it
// through signals, and tests drive it directly.

#include <cstddef>
#include <string>
#include <utility>
#include <vector>

#include <QObject>
#include <QString>
#include <QUndoStack>

#include "flexteach/common/error.hpp"
#include "flexteach/io/project.hpp"

namespace flexteach::ui {

class ProjectDocument : public QObject {
  Q_OBJECT
 public:
  explicit ProjectDocument(QObject* parent = nullptr);

  [[nodiscard]] const io::Project& project() const { return project_; }
  [[nodiscard]] io::ProjectKind kind() const { return project_.kind; }
  [[nodiscard]] QUndoStack* undoStack() { return &undo_; }
  [[nodiscard]] const QString& filePath() const { return path_; }
  [[nodiscard]] bool isModified() const { return !undo_.isClean(); }
  // "name" for the title bar: the project's name, or the file's base name.
  [[nodiscard]] QString displayName() const;
  [[nodiscard]] double value(const std::string& key) const;
  // Multi-axis projects are edited one axis at a time: the axis the parameter panel shows, the
  // table it uses (belt or arm) and the prefix of its keys ("axes[1]."; "" for one axis).
  [[nodiscard]] std::size_t activeAxis() const { return active_axis_; }
  void setActiveAxis(std::size_t axis);  // ignored when out of range or not multi
  [[nodiscard]] io::ProjectKind editKind() const;
  [[nodiscard]] std::string keyPrefix() const;

  // An edit of one field (pushes an undo command). `session` identifies one editing gesture:
  // edits of the same field with the same session merge into one undo step.
  void setParameter(const std::string& key, double value, int session);
  // Several fields at once as ONE undo step named `text` (e.g. an identified model); fields
  // whose value does not change are skipped, nothing is pushed when none changes.
  void setParameters(const std::vector<std::pair<std::string, double>>& edits, const QString& text);

  // Replaces the whole project (New, Open, an example). Clears the undo history.
  void reset(io::Project project, const QString& path);
  // The project (unchanged, unmodified) came from `path`, e.g. loaded from the command line
  // before the window existed: the title shows the file and Save writes it.
  void linkFile(const QString& path);
  // Loads a file; on failure the current project stays and the error is returned.
  Result<void> open(const QString& path);
  Result<void> saveAs(const QString& path);
  Result<void> save();

 signals:
  void valuesChanged();                       // a value changed (edit, undo, redo, reset)
  void parameterChanged(const QString& key);  // one field changed (edit, undo, redo)
  void projectReset();                        // a different project (its kind may differ)
  void activeAxisChanged();                   // the panel shows another axis
  void stateChanged();                        // title, path or modified mark changed

 private:
  friend class SetParameterCommand;
  void apply(const std::string& key, double value);

  io::Project project_;
  QString path_;
  std::size_t active_axis_ = 0;
  QUndoStack undo_;
};

}  // namespace flexteach::ui
