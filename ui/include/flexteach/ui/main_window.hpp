#pragma once
#include <QMainWindow>

#include "flexteach/io/project.hpp"

namespace flexteach::ui {

// First version: shows the project and its planned move. The GUI issue replaces it with the
// full commissioning window (MainWindow only assembles presenters and views).
class MainWindow : public QMainWindow {
  Q_OBJECT
 public:
  explicit MainWindow(io::Project project, QWidget* parent = nullptr);

 private:
  io::Project project_;
};

}  // namespace flexteach::ui
