// flexteach: the commissioning GUI.
#include <QApplication>
#include <QCommandLineParser>
#include <QIcon>
#include <QMessageBox>
#include <iostream>

#include "flexteach/common/version.hpp"
#include "flexteach/io/project.hpp"
#include "flexteach/ui/main_window.hpp"

int main(int argc, char** argv) {
  QApplication app(argc, argv);
  QApplication::setApplicationName("FlexTeach");
  QApplication::setOrganizationName("FlexTeach");
  QApplication::setApplicationVersion(flexteach::kVersionString);
  QApplication::setWindowIcon(QIcon(":/icons/flexteach.svg"));

  QCommandLineParser parser;
  parser.setApplicationDescription("FlexTeach: feed-forward commissioning of flexible servo axes");
  parser.addHelpOption();
  parser.addVersionOption();
  parser.addPositionalArgument("project", "project file (JSON); default: the paper's belt drive");
  QCommandLineOption screenshot("screenshot", "render offscreen, save a PNG and exit", "file");
  QCommandLineOption size("size", "window size for --screenshot, WxH", "WxH", "1400x900");
  parser.addOptions({screenshot, size});
  parser.process(app);

  flexteach::io::Project project = flexteach::io::defaultProject();
  if (!parser.positionalArguments().isEmpty()) {
    auto loaded = flexteach::io::loadProject(parser.positionalArguments().first().toStdString());
    if (!loaded) {
      std::cerr << "flexteach: " << loaded.error().message << "\n";
      return 2;
    }
    project = *loaded;
  }
  flexteach::ui::MainWindow window(project);
  if (parser.isSet(screenshot)) {
    const QStringList wh = parser.value(size).split('x');
    if (wh.size() == 2) window.resize(wh[0].toInt(), wh[1].toInt());
    window.show();
    QApplication::processEvents();
    if (!window.grab().save(parser.value(screenshot))) {
      std::cerr << "flexteach: cannot write " << parser.value(screenshot).toStdString() << "\n";
      return 1;
    }
    return 0;
  }
  window.show();
  return QApplication::exec();
}
