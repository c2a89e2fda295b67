#pragma once
// The Export dialog's state: the export settings (remembered in QSettings), the run to export,
// the preview of the first lines with the totals a controller is checked against, and the
// export itself (atomic write, io/export). Qt-free numerics stay in the core.

#include <functional>
#include <optional>
#include <string_view>

#include <QObject>
#include <QString>

#include "flexteach/io/export/export_params.hpp"
#include "flexteach/io/export/exporter.hpp"
#include "flexteach/ui/presenters/run_presenter.hpp"

namespace flexteach::ui {

struct ExportPreview {
  QString text;         // the first lines of the file ("" for binary formats)
  QString totals;       // samples, cycle, final value/count, peak increment, warnings
  QString error;        // why this export would be rejected; "" when it would be written
  bool warned = false;  // the totals carry warnings
};

class ExportPresenter : public QObject {
  Q_OBJECT
 public:
  explicit ExportPresenter(RunOutcome run, QObject* parent = nullptr);
  // Any other taught data (an excitation): `source` gives the exporter input for a signal kind,
  // `name` the suggested file name.
  using DataSource = std::function<Result<io::exporting::ExportData>(io::exporting::SignalKind)>;
  ExportPresenter(DataSource source, QString name, QObject* parent = nullptr);
  [[nodiscard]] bool hasCustomSource() const { return static_cast<bool>(source_); }

  [[nodiscard]] const io::exporting::ExportParams& params() const { return params_; }
  void setParams(const io::exporting::ExportParams& params);  // re-renders the preview
  [[nodiscard]] const ExportPreview& preview() const { return preview_; }
  [[nodiscard]] QString suggestedFileName() const;  // project name + the format's extension
  [[nodiscard]] bool isArm() const { return static_cast<bool>(run_.arm); }

  // Writes the file (atomic). On success remembers the settings and returns the summary.
  Result<io::exporting::ExportSummary> exportTo(const QString& path);

  // The dialog's label of an export option named by its ExportParams key ("counts_per_rev" →
  // "Counts per revolution"); the one table the dialog's form and the preview's messages use.
  [[nodiscard]] static QString optionLabel(std::string_view key);
  // A core message in the dialog's words: option keys become their labels, CLI flags go.
  [[nodiscard]] static QString dialogMessage(const std::string& core_message);

  // The settings last used (QSettings "export/…"), or the defaults.
  [[nodiscard]] static io::exporting::ExportParams rememberedParams();
  static void rememberParams(const io::exporting::ExportParams& params);

 signals:
  void previewChanged();

 private:
  [[nodiscard]] Result<io::exporting::ExportData> data() const;
  void render();

  RunOutcome run_;
  DataSource source_;
  QString name_;
  io::exporting::ExportParams params_;
  ExportPreview preview_;
};

}  // namespace flexteach::ui
