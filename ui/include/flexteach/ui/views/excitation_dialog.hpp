#pragma once
// Run → Excitation…: the design inputs (kind, band with the model's default, duration or
// periods, amplitude or the largest within the limits), Design, the preview of the signal and
// its spectrum, the achieved peaks against the motor limits (the binding one marked), Export…
// and Save to Log. Passive: the ExcitationPresenter designs and stores; the dialog shows it.

#include <QDialog>

#include "flexteach/pipeline/excitation_run.hpp"

class QCheckBox;
class QComboBox;
class QDoubleSpinBox;
class QFormLayout;
class QHBoxLayout;
class QLabel;
class QPushButton;
class QSpinBox;
class QTableWidget;

namespace flexteach::ui {

class ExcitationPresenter;
class PlotPanel;

class ExcitationDialog : public QDialog {
  Q_OBJECT
 public:
  explicit ExcitationDialog(ExcitationPresenter* presenter, QWidget* parent = nullptr);

  // The inputs on screen, as the pipeline takes them.
  [[nodiscard]] pipeline::ExcitationOptions options() const;
  void setOptions(const pipeline::ExcitationOptions& options);

  [[nodiscard]] QComboBox* kindBox() const { return kind_; }
  [[nodiscard]] QCheckBox* largestBox() const { return largest_; }
  [[nodiscard]] QDoubleSpinBox* amplitudeBox() const { return amplitude_; }
  [[nodiscard]] QPushButton* designButton() const { return design_; }
  [[nodiscard]] QPushButton* exportButton() const { return export_; }
  [[nodiscard]] QPushButton* saveButton() const { return save_; }
  [[nodiscard]] QTableWidget* limitsTable() const { return limits_; }
  [[nodiscard]] PlotPanel* signalPlot() const { return signal_plot_; }
  [[nodiscard]] PlotPanel* spectrumPlot() const { return spectrum_plot_; }
  [[nodiscard]] QString summaryText() const;

 signals:
  void exportRequested();

 private:
  QFormLayout* buildForm();
  void createResultWidgets();
  QHBoxLayout* buildButtons();
  void connectControls();
  void showResult();
  void updateEnabled();
  void setBusy(bool busy);

  ExcitationPresenter* presenter_;
  QComboBox* kind_ = nullptr;
  QDoubleSpinBox *f_low_ = nullptr, *f_high_ = nullptr, *duration_ = nullptr, *amplitude_ = nullptr;
  QSpinBox* periods_ = nullptr;
  QCheckBox* largest_ = nullptr;
  QPushButton *design_ = nullptr, *default_band_ = nullptr, *export_ = nullptr, *save_ = nullptr,
              *close_ = nullptr;
  QTableWidget* limits_ = nullptr;
  PlotPanel *signal_plot_ = nullptr, *spectrum_plot_ = nullptr;
  QLabel* summary_ = nullptr;
};

}  // namespace flexteach::ui
