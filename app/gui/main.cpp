// flexteach: the commissioning GUI.
//   flexteach [PROJECT.json] [--screenshot FILE.png] [--size WxH] [--dark] [--db FILE]
//             [--report FILE.pdf]
// With --screenshot the window is rendered offscreen once the first run has finished (the run
// presenter says so; no fixed delay), saved as PNG, and the program exits 0. --report waits the
// same way and writes the commissioning report (PDF) instead.
#include <QApplication>
#include <QBuffer>
#include <QCommandLineParser>
#include <QFileInfo>
#include <QIcon>
#include <QRegularExpression>
#include <QTimer>
#include <iostream>
#include <optional>

#include "flexteach/common/atomic_file.hpp"
#include "flexteach/common/process_tuning.hpp"
#include "flexteach/common/version.hpp"
#include "flexteach/io/project.hpp"
#include "flexteach/ui/app/experiments_controller.hpp"
#include "flexteach/ui/app/report_controller.hpp"
#include "flexteach/ui/app/settings.hpp"
#include "flexteach/ui/main_window.hpp"
#include "flexteach/ui/plot/plot_panel.hpp"
#include "flexteach/ui/presenters/experiments_presenter.hpp"
#include "flexteach/ui/presenters/project_document.hpp"

namespace {

int saveScreenshot(flexteach::ui::MainWindow& window, const QString& path) {
  QApplication::processEvents();  // let layouts settle after the result arrived
  window.plotPanel()->finishDraft();
  // Encoded in memory, then written with the checked, atomic writer (a full disk is an error
  // and leaves an old screenshot intact).
  QByteArray png;
  QBuffer buffer(&png);
  if (!buffer.open(QIODevice::WriteOnly) || !window.grab().save(&buffer, "PNG")) {
    std::cerr << "flexteach: cannot encode the screenshot as PNG\n";
    return 1;
  }
  const std::string_view bytes(png.constData(), static_cast<std::size_t>(png.size()));
  if (auto w = flexteach::common::writeFileAtomically(path.toStdString(), bytes); !w) {
    std::cerr << "flexteach: " << w.error().message << "\n";
    return 1;
  }
  return 0;
}

int saveReport(flexteach::ui::MainWindow& window, const QString& path) {
  auto pages = window.reporter()->writeTo(path);
  if (!pages) {
    std::cerr << "flexteach: " << pages.error().message << "\n";
    return 1;
  }
  return 0;
}

// What the command line asks for.
struct GuiOptions {
  QString project_file, db, output;  // output: the screenshot or report file
  bool dark = false, report = false, offscreen = false;
  QSize size{1400, 900};
};

// Parses the command line (exits on --help/--version); nullopt with a message on stderr for a
// bad --size.
std::optional<GuiOptions> parseOptions(const QApplication& app) {
  QCommandLineParser parser;
  parser.setApplicationDescription("FlexTeach: feed-forward commissioning of flexible servo axes");
  parser.addHelpOption();
  parser.addVersionOption();
  parser.addPositionalArgument("project", "project file (JSON); default: the paper's belt drive");
  QCommandLineOption screenshot("screenshot", "render offscreen, save a PNG and exit", "file");
  QCommandLineOption size("size", "window size for --screenshot, WxH", "WxH", "1400x900");
  QCommandLineOption dark("dark", "use the dark palette (also remembered from the View menu)");
  QCommandLineOption db("db",
                        "experiment log database (default: the remembered one, else "
                        "$XDG_DATA_HOME/FlexTeach/experiments.sqlite)",
                        "file");
  QCommandLineOption report("report", "run offscreen, write the commissioning report (PDF), exit",
                            "file");
  parser.addOptions({screenshot, size, dark, db, report});
  parser.process(app);

  GuiOptions o;
  o.report = parser.isSet(report);
  o.offscreen = parser.isSet(screenshot) || o.report;
  o.output = o.report ? parser.value(report) : parser.value(screenshot);
  o.dark = parser.isSet(dark);
  o.db = parser.value(db);
  if (!parser.positionalArguments().isEmpty()) {
    o.project_file = QFileInfo(parser.positionalArguments().first()).absoluteFilePath();
  }
  if (parser.isSet(size)) {
    const auto m = QRegularExpression(QStringLiteral("^(\\d+)x(\\d+)$")).match(parser.value(size));
    if (!m.hasMatch() || m.captured(1).toInt() < 200 || m.captured(2).toInt() < 150) {
      std::cerr << "flexteach: --size must be WxH (at least 200x150), got "
                << parser.value(size).toStdString() << "\n";
      return std::nullopt;
    }
    o.size = QSize(m.captured(1).toInt(), m.captured(2).toInt());
  }
  return o;
}

// --screenshot / --report: shows the window offscreen, waits until the run has settled and the
// experiment log's table has arrived, saves, and returns the exit status.
int runOffscreen(flexteach::ui::MainWindow& window, const GuiOptions& o) {
  window.setAttribute(Qt::WA_DontShowOnScreen);
  window.resize(o.size);
  window.show();
  int status = 1;
  auto* runner = window.runPresenter();
  // The report carries what an edit's re-run leaves out (a multi project's safe γ).
  if (o.report) runner->runNow(window.document()->project(), true);
  bool settled = false;
  QObject::connect(runner, &flexteach::ui::RunPresenter::settled, &window, [&] { settled = true; });
  QTimer poll;
  QObject::connect(&poll, &QTimer::timeout, &window, [&] {
    if (!settled || runner->isBusy() || window.experiments()->presenter()->pending() > 0) return;
    poll.stop();
    status = o.report ? saveReport(window, o.output) : saveScreenshot(window, o.output);
    QApplication::exit(status);
  });
  poll.start(20);
  QTimer::singleShot(120000, &window, [] {
    std::cerr << "flexteach: the run did not finish within 120 s\n";
    QApplication::exit(1);
  });
  QApplication::exec();
  return status;
}

}  // namespace

int main(int argc, char** argv) {
  // Before anything allocates: every edit reruns the pipeline, whose series then reuse the
  // previous run's memory instead of faulting in fresh pages (process_tuning.hpp).
  flexteach::tuneHeapForLargeSeries();
  QApplication app(argc, argv);
  QApplication::setApplicationName("FlexTeach");
  QApplication::setOrganizationName("FlexTeach");
  QApplication::setApplicationVersion(flexteach::kVersionString);
  QApplication::setWindowIcon(QIcon(":/icons/flexteach.svg"));
  QApplication::setDesktopFileName("flexteach");
  const auto options = parseOptions(app);
  if (!options) return 2;
  // Screenshots do not depend on (or change) the user's remembered settings.
  if (options->offscreen) QApplication::setOrganizationName("FlexTeach-screenshot");
  flexteach::ui::applyTheme(options->dark ? flexteach::ui::Theme::kDark
                                          : (options->offscreen ? flexteach::ui::Theme::kLight
                                                                : flexteach::ui::savedTheme()));

  flexteach::io::Project project = flexteach::io::defaultProject();
  if (!options->project_file.isEmpty()) {
    auto loaded = flexteach::io::loadProject(options->project_file.toStdString());
    if (!loaded) {
      std::cerr << "flexteach: " << loaded.error().message << "\n";
      return 2;
    }
    project = *loaded;
  }
  flexteach::ui::MainWindow window(project, nullptr, flexteach::ui::pipelineRunFunction(),
                                   options->db);
  if (!options->project_file.isEmpty()) window.document()->linkFile(options->project_file);
  if (!options->offscreen) {
    window.show();
    return QApplication::exec();
  }
  return runOffscreen(window, *options);
}
