#include "flexteach/ui/views/experiments_view.hpp"

#include <QCheckBox>
#include <QComboBox>
#include <QDateTime>
#include <QDir>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QLineEdit>
#include <QTableWidget>
#include <QTimeZone>
#include <QToolBar>
#include <QVBoxLayout>

namespace flexteach::ui {

namespace {

enum Column { kId, kDate, kKind, kName, kTags, kNotes, kSeries, kMeasured, kStatus, kColumns };

QString localTime(const std::string& iso_utc) {
  QDateTime t = QDateTime::fromString(QString::fromStdString(iso_utc), Qt::ISODateWithMs);
  if (!t.isValid()) return QString::fromStdString(iso_utc);
  return t.toLocalTime().toString(QStringLiteral("yyyy-MM-dd HH:mm:ss"));
}

QTableWidgetItem* readOnly(const QString& text) {
  auto* item = new QTableWidgetItem(text);
  item->setFlags(item->flags() & ~Qt::ItemIsEditable);
  return item;
}

}  // namespace

ExperimentsView::ExperimentsView(QWidget* parent) : QWidget(parent) {
  setObjectName(QStringLiteral("experimentsView"));
  createFilters();
  createTable();
  createActions();
  auto* filters = new QHBoxLayout;
  filters->addWidget(search_, 2);
  filters->addWidget(kind_);
  filters->addWidget(tag_, 1);
  filters->addWidget(date_);
  filters->addWidget(trash_);
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(4, 4, 4, 4);
  layout->addWidget(database_);
  layout->addLayout(filters);
  layout->addWidget(table_, 1);
  layout->addWidget(comparison_);
  layout->addWidget(actions_);
  connectControls();
  setDatabase(QString());
  updateButtons();
}

// The database line and the search, kind, tag, date and trash filters.
void ExperimentsView::createFilters() {
  database_ = new QLabel(this);
  database_->setTextInteractionFlags(Qt::TextSelectableByMouse);
  search_ = new QLineEdit(this);
  search_->setPlaceholderText(tr("Search name, notes, tags"));
  search_->setClearButtonEnabled(true);
  kind_ = new QComboBox(this);
  kind_->addItem(tr("All kinds"), QString());
  kind_->addItem(tr("Belt drive"), QStringLiteral("belt"));
  kind_->addItem(tr("Flexible arm"), QStringLiteral("arm"));
  tag_ = new QLineEdit(this);
  tag_->setPlaceholderText(tr("Tag"));
  tag_->setClearButtonEnabled(true);
  tag_->setMaximumWidth(120);
  date_ = new QComboBox(this);
  date_->addItem(tr("Any date"), 0);
  date_->addItem(tr("Today"), 1);
  date_->addItem(tr("Last 7 days"), 7);
  date_->addItem(tr("Last 30 days"), 30);
  trash_ = new QCheckBox(tr("Trash"), this);
  trash_->setToolTip(tr("Show the runs in the trash instead"));
}

void ExperimentsView::createTable() {
  table_ = new QTableWidget(0, kColumns, this);
  table_->setHorizontalHeaderLabels({tr("#"), tr("Date"), tr("Kind"), tr("Name"), tr("Tags"),
                                     tr("Notes"), tr("Series"), tr("Measured"), tr("Status")});
  table_->horizontalHeaderItem(kTags)->setToolTip(tr("Comma-separated; double-click to edit"));
  table_->horizontalHeaderItem(kNotes)->setToolTip(tr("Double-click to edit"));
  table_->setSelectionBehavior(QAbstractItemView::SelectRows);
  table_->setSelectionMode(QAbstractItemView::ExtendedSelection);
  table_->setEditTriggers(QAbstractItemView::DoubleClicked | QAbstractItemView::EditKeyPressed);
  table_->verticalHeader()->hide();
  table_->horizontalHeader()->setStretchLastSection(false);
  table_->horizontalHeader()->setSectionResizeMode(kNotes, QHeaderView::Stretch);
  table_->setAlternatingRowColors(true);
  table_->setMinimumHeight(60);

  comparison_ = new QLabel(this);
  comparison_->setWordWrap(true);
  comparison_->setTextInteractionFlags(Qt::TextSelectableByMouse);
  comparison_->hide();
}

void ExperimentsView::createActions() {
  // A tool bar, so that a narrow dock folds the actions into its extension menu.
  actions_ = new QToolBar(this);
  actions_->setToolButtonStyle(Qt::ToolButtonTextOnly);
  auto action = [&](const QString& text, const QString& tip) {
    QAction* a = actions_->addAction(text);
    a->setToolTip(tip);
    return a;
  };
  save_ = action(tr("Save Run"), tr("Store the run on screen with its project, metrics "
                                    "and series (Ctrl+L)"));
  open_ = action(tr("Open"), tr("Restore the run's project; its results are recomputed"));
  overlay_ = action(tr("Overlay"),
                    tr("Draw the selected runs and their latest measurement over the preview"));
  clear_ = action(tr("Clear"), tr("Remove the overlaid runs and measurements from the preview"));
  actions_->addSeparator();
  import_ = action(tr("Import…"), tr("Import a measured CSV log onto the selected run"));
  actions_->addSeparator();
  trash_button_ = action(tr("Delete…"), tr("Move the selected runs to the trash"));
  restore_ = action(tr("Restore"), tr("Take the selected runs out of the trash"));
  empty_ = action(tr("Empty Trash…"), tr("Delete the trashed runs for good"));
}

void ExperimentsView::connectControls() {
  connect(search_, &QLineEdit::textChanged, this, &ExperimentsView::filterChanged);
  connect(tag_, &QLineEdit::textChanged, this, &ExperimentsView::filterChanged);
  connect(kind_, &QComboBox::currentIndexChanged, this, &ExperimentsView::filterChanged);
  connect(date_, &QComboBox::currentIndexChanged, this, &ExperimentsView::filterChanged);
  connect(trash_, &QCheckBox::toggled, this, [this] {
    updateButtons();
    emit filterChanged();
  });
  connect(save_, &QAction::triggered, this, &ExperimentsView::saveRequested);
  connect(open_, &QAction::triggered, this, [this] {
    if (auto ids = selectedIds(); ids.size() == 1) emit openRequested(ids.front());
  });
  connect(table_, &QTableWidget::cellActivated, this, [this](int row, int column) {
    if (column == kNotes || column == kTags) return;  // those are edited in place
    emit openRequested(table_->item(row, kId)->data(Qt::UserRole).toLongLong());
  });
  connect(overlay_, &QAction::triggered, this, &ExperimentsView::overlayRequested);
  connect(clear_, &QAction::triggered, this, &ExperimentsView::clearOverlayRequested);
  connect(import_, &QAction::triggered, this, [this] {
    if (auto ids = selectedIds(); ids.size() == 1) emit importRequested(ids.front());
  });
  connect(trash_button_, &QAction::triggered, this, &ExperimentsView::trashRequested);
  connect(restore_, &QAction::triggered, this, &ExperimentsView::restoreRequested);
  connect(empty_, &QAction::triggered, this, &ExperimentsView::emptyTrashRequested);
  connect(table_, &QTableWidget::itemSelectionChanged, this, &ExperimentsView::updateButtons);
  connect(table_, &QTableWidget::itemChanged, this, &ExperimentsView::onItemChanged);
}

void ExperimentsView::setDatabase(const QString& path) {
  database_->setText(path.isEmpty() ? tr("No experiment database open")
                                    : tr("Database: %1").arg(QDir::toNativeSeparators(path)));
}

void ExperimentsView::setRuns(const std::vector<storage::RunSummary>& runs) {
  const auto selected = selectedIds();
  filling_ = true;
  table_->setSortingEnabled(false);
  table_->setRowCount(static_cast<int>(runs.size()));
  for (int row = 0; row < static_cast<int>(runs.size()); ++row) {
    const storage::RunSummary& r = runs[static_cast<std::size_t>(row)];
    auto* id = readOnly(QString::number(r.id));
    id->setData(Qt::UserRole, static_cast<qlonglong>(r.id));
    table_->setItem(row, kId, id);
    table_->setItem(row, kDate, readOnly(localTime(r.created_at)));
    table_->setItem(row, kKind, readOnly(QString::fromStdString(r.kind)));
    table_->setItem(row, kName, readOnly(QString::fromStdString(r.name)));
    QStringList tags;
    for (const auto& t : r.tags) tags << QString::fromStdString(t);
    table_->setItem(row, kTags, new QTableWidgetItem(tags.join(QStringLiteral(", "))));
    table_->setItem(row, kNotes, new QTableWidgetItem(QString::fromStdString(r.notes)));
    table_->setItem(row, kSeries, readOnly(QString::number(r.series_count)));
    table_->setItem(row, kMeasured, readOnly(QString::number(r.measurement_count)));
    table_->setItem(row, kStatus,
                    readOnly(QString::fromUtf8(storage::runStatusName(r.status).data())));
  }
  table_->resizeColumnsToContents();
  table_->horizontalHeader()->setSectionResizeMode(kNotes, QHeaderView::Stretch);
  filling_ = false;
  for (std::int64_t id : selected) selectId(id);
  updateButtons();
}

void ExperimentsView::setComparison(const QString& text) {
  comparison_->setText(text);
  comparison_->setVisible(!text.isEmpty());
}

storage::RunFilter ExperimentsView::filter() const {
  storage::RunFilter f;
  f.text = search_->text().trimmed().toStdString();
  if (!tag_->text().trimmed().isEmpty()) f.tag = tag_->text().trimmed().toStdString();
  if (!kind_->currentData().toString().isEmpty()) {
    f.kind = kind_->currentData().toString().toStdString();
  }
  if (const int days = date_->currentData().toInt(); days > 0) {
    // Local midnight `days - 1` days ago, in UTC as the log stores it.
    const QDateTime start(QDate::currentDate().addDays(1 - days), QTime(0, 0));
    f.from = start.toUTC().toString(Qt::ISODate).toStdString();
  }
  f.trash = trash_->isChecked() ? storage::TrashFilter::kOnly : storage::TrashFilter::kExclude;
  return f;
}

std::vector<std::int64_t> ExperimentsView::selectedIds() const {
  std::vector<std::int64_t> ids;
  for (const QModelIndex& index : table_->selectionModel()->selectedRows(kId)) {
    ids.push_back(index.data(Qt::UserRole).toLongLong());
  }
  std::sort(ids.begin(), ids.end());
  return ids;
}

void ExperimentsView::selectId(std::int64_t id) {
  for (int row = 0; row < table_->rowCount(); ++row) {
    if (table_->item(row, kId)->data(Qt::UserRole).toLongLong() == id) {
      table_->selectionModel()->select(table_->model()->index(row, 0),
                                       QItemSelectionModel::Select | QItemSelectionModel::Rows);
    }
  }
}

void ExperimentsView::updateButtons() {
  const auto n = selectedIds().size();
  const bool in_trash = trash_->isChecked();
  open_->setEnabled(n == 1 && !in_trash);
  overlay_->setEnabled(n >= 1 && !in_trash);
  import_->setEnabled(n == 1 && !in_trash);
  trash_button_->setEnabled(n >= 1 && !in_trash);
  restore_->setEnabled(n >= 1 && in_trash);
}

void ExperimentsView::onItemChanged(QTableWidgetItem* item) {
  if (filling_ || (item->column() != kNotes && item->column() != kTags)) return;
  const qint64 id = table_->item(item->row(), kId)->data(Qt::UserRole).toLongLong();
  if (item->column() == kNotes) {
    emit notesEdited(id, item->text());
  } else {
    QStringList tags;
    for (const QString& t : item->text().split(QLatin1Char(','), Qt::SkipEmptyParts)) {
      if (!t.trimmed().isEmpty()) tags << t.trimmed();
    }
    emit tagsEdited(id, tags);
  }
}

}  // namespace flexteach::ui
