#pragma once
// Export Taught Data: format, signal, unit and scaling, the controller settings, a preview of
// the first lines and the totals (samples, final count, peak increment). Passive: the settings
// go to the ExportPresenter, which renders the preview and writes the file.

#include <QDialog>
#include <string_view>

#include "flexteach/io/export/export_params.hpp"

class QCheckBox;
class QComboBox;
class QDoubleSpinBox;
class QFormLayout;
class QLabel;
class QPlainTextEdit;
class QPushButton;
class QSpinBox;

namespace flexteach::ui {

class ExportPresenter;

class ExportDialog : public QDialog {
  Q_OBJECT
 public:
  ExportDialog(ExportPresenter* presenter, QWidget* parent = nullptr);

  [[nodiscard]] ExportPresenter* presenter() const { return presenter_; }
  [[nodiscard]] QComboBox* formatBox() const { return format_; }
  [[nodiscard]] QComboBox* unitBox() const { return unit_; }
  [[nodiscard]] QDoubleSpinBox* countsPerRevField() const { return counts_; }
  [[nodiscard]] QDoubleSpinBox* cycleField() const { return cycle_; }  // ms, 0 = T
  [[nodiscard]] QPushButton* exportButton() const { return export_; }
  [[nodiscard]] QString previewText() const;
  [[nodiscard]] QString totalsText() const;

 signals:
  void exportRequested();  // the controller asks for the file and calls the presenter

 private:
  void createFields();
  QFormLayout* buildForm();  // labels from ExportPresenter::optionLabel
  void loadParams(const io::exporting::ExportParams& p);
  void connectFields();
  static QString optionLabel(std::string_view key);
  void pushParams();  // controls → presenter
  void showPreview();

  ExportPresenter* presenter_;
  QComboBox* format_;
  QComboBox* signal_;
  QComboBox* unit_;
  QDoubleSpinBox* counts_;
  QDoubleSpinBox* gear_;
  QDoubleSpinBox* radius_;
  QCheckBox* invert_;
  QDoubleSpinBox* cycle_;
  QDoubleSpinBox* galil_tm_;
  QCheckBox* galil_set_tm_;
  QCheckBox* relative_;
  QSpinBox* cia_exponent_;
  QCheckBox* cia_velocity_ff_;
  QDoubleSpinBox* cia_velocity_scale_;
  QCheckBox* cia_torque_ff_;
  QDoubleSpinBox* cia_rated_torque_;
  QComboBox* pmac_time_base_;
  QDoubleSpinBox* segment_;
  QPlainTextEdit* preview_;
  QLabel* status_icon_;
  QLabel* totals_;
  QPushButton* export_;
};

}  // namespace flexteach::ui
