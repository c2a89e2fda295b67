#pragma once
// Import of a measured log: the parsed file (format, encoding, delimiter, units) in a preview,
// and the mapping of its columns to time, motor position and load position, with a scale to SI
// for each (empty: from the column's unit); logs of several time bases (TwinCAT Scope) show the
// sample times and a resampling choice. Passive: the table and the first guess come in, the
// channel map goes out.

#include <QDialog>
#include <functional>

#include "flexteach/io/log_import.hpp"
#include "flexteach/storage/measurement_import.hpp"

class QCheckBox;
class QComboBox;
class QLabel;
class QLineEdit;
class QPushButton;
class QTableWidget;
class QFormLayout;

namespace flexteach::ui {

class ImportDialog : public QDialog {
  Q_OBJECT
 public:
  ImportDialog(const QString& file, const io::LogTable& table, const storage::ChannelMap& guess,
               QWidget* parent = nullptr);

  // The mapping as chosen; validated by the caller (storage::ChannelMap::validate).
  [[nodiscard]] storage::ChannelMap channelMap() const;
  [[nodiscard]] QComboBox* columnBox(int channel) const { return columns_[channel]; }
  [[nodiscard]] QLineEdit* scaleField(int channel) const { return scales_[channel]; }
  [[nodiscard]] QCheckBox* resampleBox() const { return resample_; }
  // What the import would refuse with the mapping shown ("" when nothing): the caller supplies
  // the check (ExperimentsPresenter::importFindings); the dialog shows it and disables Import.
  using MappingCheck = std::function<QString(const storage::ChannelMap&)>;
  void setMappingCheck(MappingCheck check);
  [[nodiscard]] QString findingsText() const;
  [[nodiscard]] bool importEnabled() const;

 private:
  QTableWidget* makePreview(const io::LogTable& table);  // the first rows, read-only
  // The row of channel ch (0 time, 1 motor, 2 load): column, scale and the unit hint.
  void addChannelRow(QFormLayout* form, int ch, const std::optional<storage::ChannelSpec>& spec);
  void updateHint(int channel);
  void updateFindings();

  const io::LogTable& table_;
  QComboBox* columns_[3];  // time, motor, load
  QLineEdit* scales_[3];
  QLabel* hints_[3];
  QCheckBox* resample_;  // shown for logs of several time bases
  QLabel* findings_ = nullptr;
  QPushButton* import_ = nullptr;
  MappingCheck check_;
};

}  // namespace flexteach::ui
