#pragma once
// The Experiments view: the experiment log's runs in a table with a filter (text, kind, tag,
// date, trash), in-place editing of notes and tags, and the actions on the selected runs.
// Passive: it shows the rows and the comparison it is given and emits what the user asked for.

#include <cstdint>
#include <vector>

#include <QStringList>
#include <QWidget>

#include "flexteach/storage/records.hpp"

class QCheckBox;
class QComboBox;
class QLabel;
class QLineEdit;
class QAction;
class QTableWidget;
class QToolBar;
class QTableWidgetItem;

namespace flexteach::ui {

class ExperimentsView : public QWidget {
  Q_OBJECT
 public:
  explicit ExperimentsView(QWidget* parent = nullptr);

  void setDatabase(const QString& path);
  void setRuns(const std::vector<storage::RunSummary>& runs);
  void setComparison(const QString& text);
  // The filter the controls describe (date choices are local days, converted to UTC).
  [[nodiscard]] storage::RunFilter filter() const;
  [[nodiscard]] std::vector<std::int64_t> selectedIds() const;
  void selectId(std::int64_t id);
  [[nodiscard]] QTableWidget* table() const { return table_; }
  [[nodiscard]] QLineEdit* searchField() const { return search_; }

 signals:
  void filterChanged();
  void saveRequested();
  void openRequested(qint64 id);
  void overlayRequested();
  void clearOverlayRequested();
  void importRequested(qint64 id);
  void trashRequested();
  void restoreRequested();
  void emptyTrashRequested();
  void notesEdited(qint64 id, const QString& notes);
  void tagsEdited(qint64 id, const QStringList& tags);

 private:
  void createFilters();
  void createTable();
  void createActions();  // the tool bar
  void connectControls();
  void updateButtons();
  void onItemChanged(QTableWidgetItem* item);

  QLabel* database_;
  QLineEdit* search_;
  QComboBox* kind_;
  QLineEdit* tag_;
  QComboBox* date_;
  QCheckBox* trash_;
  QTableWidget* table_;
  QLabel* comparison_;
  QAction* open_;
  QAction* overlay_;
  QAction* import_;
  QAction* trash_button_;
  QAction* restore_;
  QAction* save_ = nullptr;
  QAction* clear_ = nullptr;
  QAction* empty_ = nullptr;
  QToolBar* actions_ = nullptr;
  bool filling_ = false;
};

}  // namespace flexteach::ui
