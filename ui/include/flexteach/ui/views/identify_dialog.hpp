#pragma once
// Run → Identify Model…: choose a measured log, map its columns (prefilled by the guess), pick
// the free parameters, Fit (progress, Cancel), then the table parameter / project / identified /
// ±95 % interval / unit / relative, the fit plot (measured vs model and the residual) and "Use
// Identified Model". Passive: the IdentifyPresenter reads the log, fits and applies; the dialog
// shows what it holds.

#include <vector>

#include <QDialog>

#include "flexteach/identification/identify_belt.hpp"
#include "flexteach/pipeline/identify_model.hpp"

class QCheckBox;
class QComboBox;
class QLabel;
class QLineEdit;
class QFormLayout;
class QProgressBar;
class QPushButton;
class QTableWidget;

namespace flexteach::ui {

class IdentifyPresenter;
class PlotPanel;

class IdentifyDialog : public QDialog {
  Q_OBJECT
 public:
  explicit IdentifyDialog(IdentifyPresenter* presenter, QWidget* parent = nullptr);

  // Loads the log at `path` (what Browse… does after the file dialog; tests call it directly).
  bool setLogPath(const QString& path);
  // The mapping and free set on screen, as the core takes them.
  [[nodiscard]] pipeline::IdentifyColumns columns() const;
  [[nodiscard]] std::vector<identification::BeltParam> freeParams() const;

  [[nodiscard]] QPushButton* fitButton() const { return fit_; }
  // The log's path: typed (Enter loads it) or chosen with Browse….
  [[nodiscard]] QLineEdit* pathField() const { return path_; }
  [[nodiscard]] QPushButton* applyButton() const { return apply_; }
  [[nodiscard]] QTableWidget* table() const { return table_; }
  [[nodiscard]] PlotPanel* plot() const { return plot_; }
  [[nodiscard]] QComboBox* columnBox(int role) const { return boxes_[role]; }  // 0 time … 3 load
  [[nodiscard]] QCheckBox* freeBox(identification::BeltParam p) const {
    return free_[static_cast<int>(p)];
  }
  [[nodiscard]] QString summaryText() const;

 private:
  QFormLayout* buildForm();
  void createResultWidgets();
  void buildLayout(QFormLayout* form);  // and the buttons
  void connectControls();
  void browse();
  void fillColumns();
  void showResult();
  void setBusy(bool busy);

  IdentifyPresenter* presenter_;
  QLineEdit* path_ = nullptr;
  QComboBox* boxes_[4] = {};  // time, input, motor, load
  QCheckBox* free_[identification::kBeltParamCount] = {};
  QPushButton *fit_ = nullptr, *cancel_ = nullptr, *apply_ = nullptr;
  QPushButton *browse_ = nullptr, *close_ = nullptr;
  QProgressBar* progress_ = nullptr;
  QTableWidget* table_ = nullptr;
  QLabel* summary_ = nullptr;
  PlotPanel* plot_ = nullptr;
};

}  // namespace flexteach::ui
