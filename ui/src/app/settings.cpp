#include "flexteach/ui/app/settings.hpp"

#include <QApplication>
#include <QDir>
#include <QFileInfo>
#include <QPalette>
#include <QSettings>
#include <QStandardPaths>
#include <QStyle>
#include <QStyleFactory>

namespace flexteach::ui {

namespace {
constexpr const char* kRecentKey = "recentFiles";
constexpr const char* kThemeKey = "view/theme";
}  // namespace

QString WorkFolder::get(const QString& project_file) {
  const QString last = QSettings().value(QStringLiteral("files/work_folder")).toString();
  if (!last.isEmpty() && QFileInfo(last).isDir()) return last;
  if (!project_file.isEmpty()) return QFileInfo(project_file).absolutePath();
  return QStandardPaths::writableLocation(QStandardPaths::DocumentsLocation);
}

QString WorkFolder::fileIn(const QString& name, const QString& project_file) {
  return QDir(get(project_file)).filePath(name);
}

void WorkFolder::remember(const QString& chosen_file) {
  if (chosen_file.isEmpty()) return;
  QSettings().setValue(QStringLiteral("files/work_folder"), QFileInfo(chosen_file).absolutePath());
}

QStringList RecentFiles::list() { return QSettings().value(kRecentKey).toStringList(); }

void RecentFiles::add(const QString& path) {
  const QString absolute = QFileInfo(path).absoluteFilePath();
  QStringList files = list();
  files.removeAll(absolute);
  files.prepend(absolute);
  while (files.size() > kMax) files.removeLast();
  QSettings().setValue(kRecentKey, files);
}

void RecentFiles::remove(const QString& path) {
  QStringList files = list();
  files.removeAll(QFileInfo(path).absoluteFilePath());
  QSettings().setValue(kRecentKey, files);
}

void RecentFiles::clear() { QSettings().remove(kRecentKey); }

void applyTheme(Theme theme) {
  QApplication::setStyle(QStyleFactory::create(QStringLiteral("Fusion")));
  QPalette p;
  if (theme == Theme::kDark) {
    const QColor window(0x2b, 0x2d, 0x30), base(0x1e, 0x1f, 0x22), text(0xdf, 0xe1, 0xe5);
    const QColor disabled(0x80, 0x80, 0x80), highlight(0x3d, 0x7e, 0xd6);
    p.setColor(QPalette::Window, window);
    p.setColor(QPalette::WindowText, text);
    p.setColor(QPalette::Base, base);
    p.setColor(QPalette::AlternateBase, QColor(0x26, 0x28, 0x2b));
    p.setColor(QPalette::ToolTipBase, QColor(0x3c, 0x3f, 0x41));
    p.setColor(QPalette::ToolTipText, text);
    p.setColor(QPalette::PlaceholderText, disabled);
    p.setColor(QPalette::Text, text);
    p.setColor(QPalette::Button, QColor(0x35, 0x37, 0x3b));
    p.setColor(QPalette::ButtonText, text);
    p.setColor(QPalette::BrightText, QColor(0xff, 0x6b, 0x6b));
    p.setColor(QPalette::Link, QColor(0x6c, 0xa8, 0xff));
    p.setColor(QPalette::Highlight, highlight);
    p.setColor(QPalette::HighlightedText, Qt::white);
    p.setColor(QPalette::Mid, QColor(0x45, 0x47, 0x4a));
    p.setColor(QPalette::Dark, QColor(0x18, 0x19, 0x1b));
    p.setColor(QPalette::Light, QColor(0x4a, 0x4c, 0x50));
    p.setColor(QPalette::Shadow, Qt::black);
    for (auto role : {QPalette::Text, QPalette::WindowText, QPalette::ButtonText}) {
      p.setColor(QPalette::Disabled, role, disabled);
    }
  } else {
    p = QApplication::style()->standardPalette();
    p.setColor(QPalette::Window, QColor(0xf3, 0xf4, 0xf6));
    p.setColor(QPalette::AlternateBase, QColor(0xf6, 0xf7, 0xf9));
    p.setColor(QPalette::Highlight, QColor(0x2f, 0x6f, 0xc7));
  }
  QApplication::setPalette(p);
}

Theme savedTheme() {
  return QSettings().value(kThemeKey).toString() == QStringLiteral("dark") ? Theme::kDark
                                                                           : Theme::kLight;
}

void saveTheme(Theme theme) {
  QSettings().setValue(kThemeKey,
                       theme == Theme::kDark ? QStringLiteral("dark") : QStringLiteral("light"));
}

}  // namespace flexteach::ui
