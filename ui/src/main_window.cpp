#include "flexteach/ui/main_window.hpp"

#include <QLabel>
#include <QString>

#include "flexteach/trajectory/planner.hpp"

namespace flexteach::ui {

MainWindow::MainWindow(io::Project project, QWidget* parent)
    : QMainWindow(parent), project_(std::move(project)) {
  setWindowTitle(QString::fromStdString(project_.name) + " — FlexTeach");
  QString text = QStringLiteral("<h2>%1</h2>").arg(QString::fromStdString(project_.name).toHtmlEscaped());
  if (project_.kind == io::ProjectKind::kBelt) {
    auto tr = trajectory::planTrajectory(project_.belt.motion);
    if (tr) {
      text += QStringLiteral("<p>Move time %1 s, %2 samples at T = %3 ms</p>")
                  .arg(tr->move_time, 0, 'g', 6)
                  .arg(tr->size())
                  .arg(tr->T * 1e3, 0, 'g', 4);
    } else {
      text += QStringLiteral("<p>%1</p>").arg(QString::fromStdString(tr.error().message));
    }
  }
  auto* label = new QLabel(text, this);
  label->setMargin(24);
  setCentralWidget(label);
  resize(900, 600);
}

}  // namespace flexteach::ui
