#pragma once
// What the GUI remembers in QSettings: recent files, the work folder and the colour theme.

#include <QString>
#include <QStringList>

namespace flexteach::ui {

class RecentFiles {
 public:
  static constexpr int kMax = 8;
  [[nodiscard]] static QStringList list();
  static void add(const QString& path);  // moves it to the front
  static void remove(const QString& path);
  static void clear();
};

// The one folder every file dialog starts in: the folder of the last file chosen in any of them,
// else the project file's folder, else the user's Documents.
class WorkFolder {
 public:
  [[nodiscard]] static QString get(const QString& project_file = {});
  // `name` in that folder (a dialog's suggested file).
  [[nodiscard]] static QString fileIn(const QString& name, const QString& project_file = {});
  static void remember(const QString& chosen_file);  // its folder becomes the work folder
};

enum class Theme { kLight, kDark };

// Fusion style with a light or a dark palette, applied to the whole application.
void applyTheme(Theme theme);
[[nodiscard]] Theme savedTheme();
void saveTheme(Theme theme);

}  // namespace flexteach::ui
