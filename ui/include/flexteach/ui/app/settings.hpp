#pragma once
// What the GUI remembers in QSettings: recent files and the colour theme.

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

enum class Theme { kLight, kDark };

// Fusion style with a light or a dark palette, applied to the whole application.
void applyTheme(Theme theme);
[[nodiscard]] Theme savedTheme();
void saveTheme(Theme theme);

}  // namespace flexteach::ui
