// main of test_ui: a QApplication on the offscreen platform, settings in a temporary folder.
#include <gtest/gtest.h>

#include <QApplication>
#include <QSettings>
#include <QTemporaryDir>
#include <QThreadPool>

int main(int argc, char** argv) {
  if (qEnvironmentVariableIsEmpty("QT_QPA_PLATFORM")) qputenv("QT_QPA_PLATFORM", "offscreen");
  ::testing::InitGoogleTest(&argc, argv);
  QApplication app(argc, argv);
  QThreadPool::globalInstance()->setMaxThreadCount(4);  // tests block workers on purpose
  QApplication::setOrganizationName(QStringLiteral("FlexTeachTest"));
  QApplication::setApplicationName(QStringLiteral("test_ui"));
  QTemporaryDir settings_dir;
  // The experiment log the main window opens by default lives there too, never in $HOME.
  qputenv("XDG_DATA_HOME", settings_dir.path().toUtf8());
  QSettings::setDefaultFormat(QSettings::IniFormat);
  QSettings::setPath(QSettings::IniFormat, QSettings::UserScope, settings_dir.path());
  return RUN_ALL_TESTS();
}
