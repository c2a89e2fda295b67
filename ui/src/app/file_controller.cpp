#include "flexteach/ui/app/file_controller.hpp"

#include <QFileDialog>
#include <QFileInfo>
#include <QMessageBox>
#include <QStandardPaths>

#include "flexteach/ui/app/settings.hpp"
#include "flexteach/ui/params/param_table.hpp"
#include "flexteach/ui/presenters/project_document.hpp"

namespace flexteach::ui {

namespace {
const QString kFilter = QObject::tr("FlexTeach projects (*.json);;All files (*)");
}

FileController::FileController(ProjectDocument* document, QWidget* window)
    : QObject(window), document_(document), window_(window) {}

void FileController::showError(const QString& title, const QString& message) {
  last_error_ = message;
  auto* box = new QMessageBox(QMessageBox::Critical, title, message, QMessageBox::Ok, window_);
  box->setObjectName(QStringLiteral("errorDialog"));
  box->setAttribute(Qt::WA_DeleteOnClose);
  box->open();  // window-modal, does not block the event loop
}

bool FileController::openPath(const QString& path) {
  if (auto r = document_->open(path); !r) {
    showError(tr("Cannot open project"), QString::fromStdString(r.error().message));
    return false;
  }
  RecentFiles::add(path);
  emit recentFilesChanged();
  return true;
}

bool FileController::saveAsPath(const QString& path) {
  const auto errors = validationErrors(document_->project());
  if (!errors.empty()) {
    showError(tr("Cannot save project"), tr("The project has an invalid value:\n%1")
                                             .arg(QString::fromStdString(errors.begin()->second)));
    return false;
  }
  if (auto r = document_->saveAs(path); !r) {
    showError(tr("Cannot save project"), QString::fromStdString(r.error().message));
    return false;
  }
  RecentFiles::add(path);
  emit recentFilesChanged();
  return true;
}

bool FileController::openExample(const QString& file_name) {
  for (const io::ExampleProject& e : io::embeddedExamples()) {
    if (QString::fromUtf8(e.file_name.data(), qsizetype(e.file_name.size())) != file_name) {
      continue;
    }
    auto project = io::parseProject(e.json);
    if (!project) {
      showError(tr("Cannot open example"), QString::fromStdString(project.error().message));
      return false;
    }
    document_->reset(std::move(*project), QString());
    return true;
  }
  showError(tr("Cannot open example"), tr("There is no example %1.").arg(file_name));
  return false;
}

void FileController::newProject(io::ProjectKind kind) {
  if (!maybeSave()) return;
  io::Project p;
  p.kind = kind;
  p.name = kind == io::ProjectKind::kArm ? tr("New arm").toStdString()
                                         : tr("New belt drive").toStdString();
  document_->reset(std::move(p), QString());
}

void FileController::open() {
  if (!maybeSave()) return;
  const QString path = QFileDialog::getOpenFileName(
      window_, tr("Open project"), WorkFolder::get(document_->filePath()), kFilter);
  if (path.isEmpty()) return;
  WorkFolder::remember(path);
  openPath(path);
}

bool FileController::save() {
  if (document_->filePath().isEmpty()) return saveAs();
  return saveAsPath(document_->filePath());
}

bool FileController::saveAs() {
  const QString suggestion = document_->filePath().isEmpty()
                                 ? WorkFolder::fileIn(QStringLiteral("project.json"))
                                 : document_->filePath();
  QString path = QFileDialog::getSaveFileName(window_, tr("Save project as"), suggestion, kFilter);
  if (path.isEmpty()) return false;
  WorkFolder::remember(path);
  if (QFileInfo(path).suffix().isEmpty()) path += QStringLiteral(".json");
  return saveAsPath(path);
}

void FileController::openRecent(const QString& path) {
  if (!maybeSave()) return;
  if (!QFileInfo::exists(path)) {
    RecentFiles::remove(path);
    emit recentFilesChanged();
    showError(tr("Cannot open project"), tr("%1 no longer exists.").arg(path));
    return;
  }
  openPath(path);
}

bool FileController::maybeSave() {
  if (!document_->isModified()) return true;
  const auto answer = QMessageBox::warning(
      window_, tr("Unsaved changes"),
      tr("“%1” has unsaved changes. Save them?").arg(document_->displayName()),
      QMessageBox::Save | QMessageBox::Discard | QMessageBox::Cancel, QMessageBox::Save);
  if (answer == QMessageBox::Save) return save();
  return answer == QMessageBox::Discard;
}

}  // namespace flexteach::ui
