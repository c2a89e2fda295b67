// GUI edit-to-frame benchmark (issues 8, 23): the real MainWindow offscreen, on the paper's belt
// (compensation.gamma 140 ↔ 130 rad/s) and on P2's arm with its payload (arm.M_p 0.12 ↔ 0.1 kg).
// `bench_gui [belt|arm]` runs one case (default both); FLEXTEACH_BENCH_EDITS sets the number of
// edits (default 100).
// 100 times: edit the case's field (alternating between two values) through the signal the
// parameter table emits (ParameterPanel::editRequested, i.e. the same path as typing into the
// field), then run the event loop until the plot has been replotted with the new run
// (RunPresenter::beltRunReady for this edit's generation, then QCustomPlot::afterReplot), and
// record the wall time from the edit to that replot. That first replot after an edit is a draft
// (1-pixel pens, PlotPanel::isDraft); the full-quality redraw follows once the edits pause.
//
// Two passes: with the window's own interval (what a user sees: an edit after a quiet spell
// runs at once, edits within the interval are coalesced; the interval adapts to the run time,
// 0 ms for the paper's belt; "shipped": true), and with the interval set to 0 (the latency of the
// run plus the redraw alone). Prints one JSON object per pass on stdout (read by
// bench/compare/report.py): median and 95th percentile in ms, and the mean run time the
// presenter measured, and the median CPU time of the whole process per edit (GUI thread and the
// run's worker: the work itself, less sensitive than wall time to other load on a shared
// machine). Run with QT_QPA_PLATFORM=offscreen (set here when unset).
#include <QApplication>
#include <QElapsedTimer>
#include <QEventLoop>
#include <QTemporaryDir>
#include <QTimer>
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <string>
#include <vector>

#include "flexteach/common/process_tuning.hpp"
#include "flexteach/io/project.hpp"
#include "flexteach/ui/main_window.hpp"
#include "flexteach/ui/params/param_table.hpp"
#include "flexteach/ui/plot/plot_panel.hpp"
#include "flexteach/ui/presenters/project_document.hpp"
#include "flexteach/ui/presenters/run_presenter.hpp"
#include "flexteach/ui/views/parameter_panel.hpp"
#include "qcustomplot.h"

namespace {

using namespace flexteach;

constexpr int kDefaultEdits = 100;
constexpr int kTimeoutMs = 30000;  // per edit: a hung run fails the benchmark instead of hanging

struct Case {
  const char* name;     // the benchmark's name in the JSON line
  const char* example;  // embedded example file, "" for io::defaultProject()
  const char* key;      // the field edited
  double a, b;          // the two values it alternates between (b: the example's own)
};
constexpr Case kCases[] = {
    {"gui_edit_to_frame", "", "compensation.gamma", 140.0, 130.0},
    {"gui_arm_edit_to_frame", "paper-arm-payload.json", "arm.M_p", 0.12, 0.1},
};

int edits() {
  const char* e = std::getenv("FLEXTEACH_BENCH_EDITS");
  const int n = e ? std::atoi(e) : kDefaultEdits;
  return n > 0 ? n : kDefaultEdits;
}

io::Project projectOf(const Case& c) {
  if (c.example[0] == '\0') return io::defaultProject();
  for (const auto& e : io::embeddedExamples()) {
    if (e.file_name == c.example) {
      if (auto p = io::parseProject(e.json)) return *p;
    }
  }
  std::fprintf(stderr, "bench_gui: example %s is not embedded\n", c.example);
  std::exit(1);
}

double percentile(std::vector<double> v, double q) {
  std::sort(v.begin(), v.end());
  const double pos = q * static_cast<double>(v.size() - 1);
  const auto lo = static_cast<std::size_t>(pos);
  const std::size_t hi = std::min(lo + 1, v.size() - 1);
  return v[lo] + (pos - static_cast<double>(lo)) * (v[hi] - v[lo]);
}

// Runs the event loop until `done` holds (checked after every replot and run result) or the
// timeout; false on timeout.
template <typename Pred>
bool waitUntil(ui::MainWindow& window, Pred done) {
  QEventLoop loop;
  auto check = [&] {
    if (done()) loop.quit();
  };
  const auto c1 = QObject::connect(window.plotPanel()->plot(), &QCustomPlot::afterReplot, &loop,
                                   check, Qt::DirectConnection);
  const auto c2 = QObject::connect(window.runPresenter(), &ui::RunPresenter::settled, &loop, check);
  QTimer timeout;
  timeout.setSingleShot(true);
  bool timed_out = false;
  QObject::connect(&timeout, &QTimer::timeout, &loop, [&] {
    timed_out = true;
    loop.quit();
  });
  timeout.start(kTimeoutMs);
  if (!done()) loop.exec();
  QObject::disconnect(c1);
  QObject::disconnect(c2);
  return !timed_out;
}

double processCpuMs() {
  timespec ts{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) * 1e3 + static_cast<double>(ts.tv_nsec) * 1e-6;
}

struct Pass {
  std::vector<double> ms;
  std::vector<double> cpu_ms;
  double run_seconds = 0.0;  // sum of the presenter's run times
};

// debounce_ms < 0: the presenter's own (adaptive) interval, as shipped.
bool measure(ui::MainWindow& window, const Case& c, int debounce_ms, Pass& out) {
  auto* runner = window.runPresenter();
  if (debounce_ms >= 0) runner->setDebounce(debounce_ms);
  int session = 1000;
  const int n = edits();
  for (int i = 0; i < n; ++i) {
    const double value = i % 2 == 0 ? c.a : c.b;
    // Set by the first replot after the presenter accepted this edit's result. The window
    // replots synchronously inside its beltRunReady slot, after the presenter stored the result.
    const quint64 before = runner->acceptedGeneration();
    bool replotted = false;
    const auto c_replot =
        QObject::connect(window.plotPanel()->plot(), &QCustomPlot::afterReplot, &window, [&] {
          const auto& last = runner->lastResult();
          if (runner->acceptedGeneration() > before && last.project &&
              ui::paramValue(*last.project, c.key) == value) {
            replotted = true;
          }
        });
    const double cpu0 = processCpuMs();
    QElapsedTimer timer;
    timer.start();
    // The parameter table's signal: MainWindow forwards it to ProjectDocument::setParameter,
    // whose valuesChanged makes the presenter request a run.
    emit window.parameterPanel()->editRequested(QString::fromLatin1(c.key), value, ++session);
    const bool ok = waitUntil(window, [&] { return replotted; });
    const double ms = static_cast<double>(timer.nsecsElapsed()) * 1e-6;
    const double cpu_ms = processCpuMs() - cpu0;
    QObject::disconnect(c_replot);
    if (!ok) {
      std::fprintf(stderr, "bench_gui: edit %d (%s = %g) was not replotted within %d ms\n", i,
                   c.key, value, kTimeoutMs);
      return false;
    }
    out.ms.push_back(ms);
    out.cpu_ms.push_back(cpu_ms);
    out.run_seconds += runner->lastResult().seconds;
    // Let the window finish what the result triggered (metrics, status) before the next edit.
    QApplication::processEvents();
  }
  return true;
}

void print(const char* name, bool shipped, int debounce_ms, bool default_heap, const Pass& p) {
  std::printf(
      "{\"benchmark\": \"%s\", \"shipped\": %s, \"debounce_ms\": %d, \"heap\": \"%s\", "
      "\"edits\": %zu, "
      "\"median_ms\": %.3f, \"p95_ms\": %.3f, \"min_ms\": %.3f, \"max_ms\": %.3f, "
      "\"mean_run_ms\": %.3f, \"median_cpu_ms\": %.3f}\n",
      name, shipped ? "true" : "false", debounce_ms, default_heap ? "glibc default" : "tuned",
      p.ms.size(), percentile(p.ms, 0.5), percentile(p.ms, 0.95),
      *std::min_element(p.ms.begin(), p.ms.end()), *std::max_element(p.ms.begin(), p.ms.end()),
      1e3 * p.run_seconds / static_cast<double>(p.ms.size()), percentile(p.cpu_ms, 0.5));
  std::fflush(stdout);
}

int runCase(const Case& c, QTemporaryDir& dir, bool default_heap) {
  ui::MainWindow window(projectOf(c), nullptr, ui::pipelineRunFunction(),
                        dir.filePath(QStringLiteral("experiments-%1.sqlite").arg(c.name)));
  window.setAttribute(Qt::WA_DontShowOnScreen);
  window.resize(1400, 900);
  window.show();
  // The first run (the window starts one for its project) and its replot.
  if (!waitUntil(window, [&] {
        auto* r = window.runPresenter();
        return !r->isBusy() && r->runsInFlight() == 0 && r->lastResult().project != nullptr;
      })) {
    std::fprintf(stderr, "bench_gui: the first run of %s did not finish\n", c.name);
    return 1;
  }
  QApplication::processEvents();
  int status = 0;
  for (const int debounce : {-1, 0}) {
    Pass p;
    if (!measure(window, c, debounce, p)) {
      status = 1;
      break;
    }
    // As shipped, the interval the presenter adapted to (the runs' wall time, 16 … 120 ms).
    print(c.name, debounce < 0, debounce < 0 ? window.runPresenter()->debounce() : debounce,
          default_heap, p);
  }
  window.document()->undoStack()->setClean();  // no "save changes?" on the way out
  return status;
}

}  // namespace

int main(int argc, char** argv) {
  // As the GUI's main does; FLEXTEACH_BENCH_DEFAULT_HEAP=1 measures glibc's default heap.
  const bool default_heap = std::getenv("FLEXTEACH_BENCH_DEFAULT_HEAP") != nullptr;
  if (!default_heap) flexteach::tuneHeapForLargeSeries();
  if (std::getenv("QT_QPA_PLATFORM") == nullptr) setenv("QT_QPA_PLATFORM", "offscreen", 1);
  QApplication app(argc, argv);
  // Neither the user's settings nor their experiment log are read or written.
  QApplication::setOrganizationName("FlexTeach-bench");
  QApplication::setApplicationName("FlexTeach-bench");
  QTemporaryDir dir;
  if (!dir.isValid()) {
    std::fprintf(stderr, "bench_gui: no temporary directory\n");
    return 1;
  }
  const std::string only = argc > 1 ? argv[1] : "";
  int status = 0;
  for (const Case& c : kCases) {
    const bool arm = std::string(c.key).rfind("arm.", 0) == 0;
    if (!only.empty() && only != (arm ? "arm" : "belt")) continue;
    if (runCase(c, dir, default_heap) != 0) status = 1;
  }
  return status;
}
