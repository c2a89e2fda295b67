#include "flexteach/ui/views/import_dialog.hpp"

#include <algorithm>

#include <QCheckBox>
#include <QComboBox>
#include <QDialogButtonBox>
#include <QFileInfo>
#include <QFormLayout>
#include <QHeaderView>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QTableWidget>
#include <QVBoxLayout>

namespace flexteach::ui {

namespace {

constexpr int kPreviewRows = 200;
const char* const kChannelNames[3] = {"Time", "Motor position", "Load position"};

// "name [unit]", with the sample time for logs of several time bases (TwinCAT Scope).
QString columnLabel(const io::LogColumn& c) {
  const QString name = QString::fromStdString(c.name);
  QString label =
      c.unit.empty() ? name : QStringLiteral("%1 [%2]").arg(name, QString::fromStdString(c.unit));
  if (c.time_column && c.sample_time_s > 0.0) {
    label += QStringLiteral(" · %1 ms").arg(c.sample_time_s * 1e3, 0, 'g', 6);
  }
  return label;
}

QString delimiterName(char d) {
  switch (d) {
    case '\t':
      return QObject::tr("tab");
    case ';':
      return QObject::tr("semicolon");
    case ',':
      return QObject::tr("comma");
    default:
      return QObject::tr("blanks");
  }
}

}  // namespace

ImportDialog::ImportDialog(const QString& file, const io::LogTable& table,
                           const storage::ChannelMap& guess, QWidget* parent)
    : QDialog(parent), table_(table) {
  setWindowTitle(tr("Import Measurement — %1").arg(QFileInfo(file).fileName()));
  setObjectName(QStringLiteral("importDialog"));
  auto* summary =
      new QLabel(tr("%1, %2, %3 delimiter, decimal %4; %5 rows × %6 columns (lines %7–%8)")
                     .arg(QString::fromUtf8(io::logFormatName(table.format).data()),
                          QString::fromStdString(table.encoding), delimiterName(table.delimiter),
                          table.decimal_comma ? tr("comma") : tr("point"))
                     .arg(table.rows())
                     .arg(table.columns.size())
                     .arg(table.first_data_line)
                     .arg(table.last_data_line),
                 this);
  summary->setWordWrap(true);

  QTableWidget* preview = makePreview(table);

  auto* form = new QFormLayout;
  const std::optional<storage::ChannelSpec> specs[3] = {guess.time, guess.motor, guess.load};
  for (int ch = 0; ch < 3; ++ch) addChannelRow(form, ch, specs[ch]);

  const bool bases = std::any_of(table.columns.begin(), table.columns.end(),
                                 [](const io::LogColumn& c) { return c.time_column.has_value(); });
  resample_ = new QCheckBox(tr("Resample channels of another time base onto the time column "
                               "(only integer multiples of its sample time)"),
                            this);
  resample_->setChecked(guess.resample);
  resample_->setVisible(bases);
  connect(resample_, &QCheckBox::toggled, this, &ImportDialog::updateFindings);
  form->addRow(QString(), resample_);

  findings_ = new QLabel(this);
  findings_->setObjectName(QStringLiteral("importFindings"));
  findings_->setWordWrap(true);
  findings_->setTextInteractionFlags(Qt::TextSelectableByMouse);
  findings_->setStyleSheet(QStringLiteral("color: #d32f2f;"));
  findings_->hide();
  auto* buttons = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel, this);
  import_ = buttons->button(QDialogButtonBox::Ok);
  import_->setText(tr("Import"));
  connect(buttons, &QDialogButtonBox::accepted, this, &QDialog::accept);
  connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);

  auto* layout = new QVBoxLayout(this);
  layout->addWidget(summary);
  for (const auto& w : table.warnings) {
    auto* l = new QLabel(QStringLiteral("⚠ ") + QString::fromStdString(w.message), this);
    l->setWordWrap(true);
    layout->addWidget(l);
  }
  layout->addWidget(preview, 1);
  layout->addLayout(form);
  layout->addWidget(findings_);
  layout->addWidget(buttons);
  resize(820, 560);
}

void ImportDialog::addChannelRow(QFormLayout* form, int ch,
                                 const std::optional<storage::ChannelSpec>& spec) {
  const io::LogTable& table = table_;
  columns_[ch] = new QComboBox(this);
  if (ch > 0) columns_[ch]->addItem(tr("(none)"), -1);
  for (std::size_t i = 0; i < table.columns.size(); ++i) {
    columns_[ch]->addItem(columnLabel(table.columns[i]), static_cast<int>(i));
  }
  if (spec) {
    auto index = storage::findColumn(table, spec->column);
    if (index) columns_[ch]->setCurrentIndex(columns_[ch]->findData(static_cast<int>(*index)));
  } else {
    columns_[ch]->setCurrentIndex(0);
  }
  scales_[ch] = new QLineEdit(this);
  scales_[ch]->setPlaceholderText(tr("from the unit"));
  scales_[ch]->setToolTip(ch == 0 ? tr("Factor from the column's values to seconds")
                                  : tr("Factor from the column's values to radians"));
  if (spec && spec->scale) scales_[ch]->setText(QString::number(*spec->scale, 'g', 12));
  hints_[ch] = new QLabel(this);
  auto* row = new QHBoxLayout;
  row->addWidget(columns_[ch], 2);
  row->addWidget(new QLabel(tr("× scale"), this));
  row->addWidget(scales_[ch], 1);
  row->addWidget(hints_[ch], 2);
  form->addRow(tr(kChannelNames[ch]) + QLatin1Char(':'), row);
  connect(columns_[ch], &QComboBox::currentIndexChanged, this, [this, ch] {
    updateHint(ch);
    updateFindings();
  });
  connect(scales_[ch], &QLineEdit::textChanged, this, [this, ch] {
    updateHint(ch);
    updateFindings();
  });
  updateHint(ch);
}

QTableWidget* ImportDialog::makePreview(const io::LogTable& table) {
  auto* preview =
      new QTableWidget(static_cast<int>(std::min<std::size_t>(table.rows(), kPreviewRows)),
                       static_cast<int>(table.columns.size()), this);
  QStringList headers;
  for (const auto& c : table.columns) headers << columnLabel(c);
  preview->setHorizontalHeaderLabels(headers);
  preview->setEditTriggers(QAbstractItemView::NoEditTriggers);
  for (int col = 0; col < preview->columnCount(); ++col) {
    const auto& values = table.columns[static_cast<std::size_t>(col)].values;
    // Columns of a slower time base are shorter (TwinCAT Scope): their rows stay empty.
    const int n = static_cast<int>(std::min<std::size_t>(values.size(), kPreviewRows));
    for (int row = 0; row < n; ++row) {
      preview->setItem(
          row, col,
          new QTableWidgetItem(QString::number(values[static_cast<std::size_t>(row)], 'g', 10)));
    }
  }
  preview->resizeColumnsToContents();
  return preview;
}

void ImportDialog::updateHint(int channel) {
  const int index = columns_[channel]->currentData().toInt();
  if (index < 0) {
    hints_[channel]->clear();
    return;
  }
  const auto& column = table_.columns[static_cast<std::size_t>(index)];
  if (!scales_[channel]->text().trimmed().isEmpty()) {
    bool ok = false;
    const double s = scales_[channel]->text().toDouble(&ok);
    hints_[channel]->setText(ok && s > 0 ? tr("scale given") : tr("⚠ not a positive number"));
    return;
  }
  auto scale = storage::unitScale(column.unit, channel == 0);
  if (!scale) {
    hints_[channel]->setText(QStringLiteral("⚠ ") + QString::fromStdString(scale.error().message));
  } else if (column.unit.empty()) {
    hints_[channel]->setText(channel == 0 ? tr("no unit: taken as s")
                                          : tr("no unit: taken as rad"));
  } else {
    hints_[channel]->setText(
        tr("%1 → ×%2").arg(QString::fromStdString(column.unit)).arg(*scale, 0, 'g', 10));
  }
}

void ImportDialog::setMappingCheck(MappingCheck check) {
  check_ = std::move(check);
  updateFindings();
}

void ImportDialog::updateFindings() {
  if (!check_ || !findings_) return;
  const storage::ChannelMap map = channelMap();
  // An incomplete mapping (no position channel yet) is said at Import, not as a finding.
  const QString text = map.validate() ? check_(map) : QString();
  findings_->setText(text);
  findings_->setVisible(!text.isEmpty());
  import_->setEnabled(text.isEmpty());
}

QString ImportDialog::findingsText() const {
  return findings_->isHidden() ? QString() : findings_->text();
}
bool ImportDialog::importEnabled() const { return import_->isEnabled(); }

storage::ChannelMap ImportDialog::channelMap() const {
  storage::ChannelMap map;
  std::optional<storage::ChannelSpec> specs[3];
  for (int ch = 0; ch < 3; ++ch) {
    const int index = columns_[ch]->currentData().toInt();
    if (index < 0) continue;
    storage::ChannelSpec spec;
    spec.column = "#" + std::to_string(index + 1);
    bool ok = false;
    const double s = scales_[ch]->text().toDouble(&ok);
    if (!scales_[ch]->text().trimmed().isEmpty())
      spec.scale = ok ? s : std::numeric_limits<double>::quiet_NaN();
    specs[ch] = spec;
  }
  map.time = specs[0].value_or(storage::ChannelSpec{});
  map.motor = specs[1];
  map.load = specs[2];
  map.resample = resample_->isChecked();
  return map;
}

}  // namespace flexteach::ui
