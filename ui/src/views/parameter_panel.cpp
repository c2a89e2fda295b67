#include "flexteach/ui/views/parameter_panel.hpp"

#include <algorithm>

#include <QCheckBox>
#include <QComboBox>
#include <QEvent>
#include <QGridLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QScrollArea>
#include <QStyle>
#include <QVBoxLayout>
#include <cmath>

#include "flexteach/ui/params/param_table.hpp"
#include "flexteach/ui/views/number_spin_box.hpp"

namespace flexteach::ui {

struct ParameterPanel::Field {
  const ParamMeta* meta = nullptr;
  NumberSpinBox* spin = nullptr;
  QComboBox* combo = nullptr;
  QCheckBox* check = nullptr;
  QLabel* message = nullptr;
  QWidget* editor = nullptr;
};

ParameterPanel::ParameterPanel(QWidget* parent) : QWidget(parent) {
  auto* outer = new QVBoxLayout(this);
  outer->setContentsMargins(0, 0, 0, 0);
  axis_row_ = new QWidget(this);
  auto* axis_layout = new QHBoxLayout(axis_row_);
  axis_layout->setContentsMargins(6, 6, 6, 0);
  auto* axis_label = new QLabel(tr("Axis"), axis_row_);
  axis_box_ = new QComboBox(axis_row_);
  axis_box_->setObjectName(QStringLiteral("axisBox"));
  axis_box_->setToolTip(tr("The axis of the multi-axis project whose parameters are shown"));
  axis_label->setBuddy(axis_box_);
  axis_layout->addWidget(axis_label);
  axis_layout->addWidget(axis_box_, 1);
  axis_row_->hide();
  outer->addWidget(axis_row_);
  connect(axis_box_, qOverload<int>(&QComboBox::activated), this, &ParameterPanel::axisSelected);
  scroll_ = new QScrollArea(this);
  scroll_->setWidgetResizable(true);
  scroll_->setFrameShape(QFrame::NoFrame);
  scroll_->setHorizontalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
  scroll_->setVerticalScrollBarPolicy(Qt::ScrollBarAlwaysOn);  // its width is always reserved
  outer->addWidget(scroll_);
  content_ = new QWidget(scroll_);
  content_layout_ = new QVBoxLayout(content_);
  content_layout_->setContentsMargins(6, 6, 6, 6);
  scroll_->setWidget(content_);
  setKind(io::ProjectKind::kBelt);
}

QSize ParameterPanel::minimumSizeHint() const {
  const int bar = style()->pixelMetric(QStyle::PM_ScrollBarExtent, nullptr, scroll_);
  const int width =
      std::max(content_->minimumSizeHint().width(), axis_row_->minimumSizeHint().width()) + bar +
      2 * scroll_->frameWidth();
  return {width, 120};
}

QSize ParameterPanel::sizeHint() const {
  return {minimumSizeHint().width(), QWidget::sizeHint().height()};
}

ParameterPanel::~ParameterPanel() {
  for (auto& [key, f] : fields_) delete f;  // the widgets are Qt children; the records are ours
}

void ParameterPanel::setAxes(const QStringList& axes, int current) {
  axis_box_->clear();
  axis_box_->addItems(axes);
  axis_box_->setCurrentIndex(current);
  axis_row_->setVisible(!axes.isEmpty());
}

void ParameterPanel::setKind(io::ProjectKind kind) {
  kind_ = kind;
  for (auto& [key, f] : fields_) delete f;
  fields_.clear();
  while (QLayoutItem* item = content_layout_->takeAt(0)) {
    if (item->widget()) {
      item->widget()->hide();
      item->widget()->deleteLater();
    }
    delete item;
  }
  general_error_ = new QLabel(content_);
  general_error_->setObjectName(QStringLiteral("generalError"));
  general_error_->setWordWrap(true);
  general_error_->setStyleSheet(QStringLiteral("color: #d32f2f;"));
  general_error_->hide();
  content_layout_->addWidget(general_error_);

  notes_.clear();
  QString current;
  QGroupBox* group = nullptr;
  QGridLayout* grid = nullptr;
  int row = 0;
  for (const ParamMeta& meta : paramTable(kind)) {
    if (meta.group != current) {
      current = meta.group;
      group = new QGroupBox(current, content_);
      grid = new QGridLayout(group);
      grid->setColumnStretch(1, 1);
      grid->setHorizontalSpacing(6);
      grid->setVerticalSpacing(3);
      content_layout_->addWidget(group);
      // A note on what the last run did with this section's settings (setSectionNote).
      auto* note = new QLabel(group);
      note->setObjectName(QStringLiteral("sectionNote"));
      note->setWordWrap(true);
      note->setTextInteractionFlags(Qt::TextSelectableByMouse);
      note->setVisible(!notes_text_[current].isEmpty());
      note->setText(notes_text_[current]);
      grid->addWidget(note, 0, 0, 1, -1);
      notes_[current] = note;
      row = 1;
    }
    addField(meta, group, grid, row);
    row += 2;
  }
  content_layout_->addStretch(1);
  updateGeometry();  // other fields, another minimum width
}

void ParameterPanel::setSectionNote(const QString& section, const QString& text) {
  notes_text_[section] = text;
  if (auto it = notes_.find(section); it != notes_.end()) {
    it->second->setText(text);
    it->second->setVisible(!text.isEmpty());
  }
}

QString ParameterPanel::sectionNote(const QString& section) const {
  auto it = notes_text_.find(section);
  return it == notes_text_.end() ? QString() : it->second;
}

void ParameterPanel::addField(const ParamMeta& meta, QWidget* group, QGridLayout* grid, int row) {
  auto* f = new Field;
  f->meta = &meta;
  const QString tip = fullTooltip(meta);
  const QString text = meta.symbol.isEmpty() ? meta.name : meta.name + "&nbsp; " + meta.symbol;
  auto* label = new QLabel(text, group);
  label->setTextFormat(Qt::RichText);
  label->setToolTip(tip);
  const std::string key = meta.key;
  const QString qkey = QString::fromStdString(key);
  if (meta.type == ParamType::kChoice) {
    f->combo = new QComboBox(group);
    f->combo->addItems(meta.choice_labels);
    f->combo->setSizeAdjustPolicy(QComboBox::AdjustToMinimumContentsLengthWithIcon);
    f->combo->setMinimumContentsLength(14);
    connect(f->combo, qOverload<int>(&QComboBox::activated), this,
            [this, qkey](int index) { emit editRequested(qkey, index, -1); });
    f->editor = f->combo;
  } else {
    f->spin = new NumberSpinBox(group);
    f->spin->setFixedStep(meta.step);
    f->spin->setZeroStep(meta.max > 0 ? meta.max * 1e-3 : 1e-3);
    f->spin->installEventFilter(this);
    f->spin->setProperty("paramKey", qkey);
    connect(f->spin, &QDoubleSpinBox::valueChanged, this,
            [this, key, qkey](double v) { emit editRequested(qkey, v, sessionOf(key)); });
    connect(f->spin, &QAbstractSpinBox::editingFinished, this, [this, key] { newSession(key); });
    f->editor = f->spin;
    if (meta.type == ParamType::kOptional) {
      f->check = new QCheckBox(group);
      f->check->setToolTip(tr("Check this limit"));
      const QSignalBlocker block(f->spin);  // a starting value, not an edit
      f->spin->setValue(std::sqrt(meta.min * meta.max));
      connect(f->check, &QCheckBox::toggled, this, [this, f, qkey](bool on) {
        f->spin->setEnabled(on);
        emit editRequested(qkey, on ? f->spin->value() : std::nan(""), -1);
      });
    }
  }
  f->editor->setToolTip(tip);
  f->editor->setObjectName(qkey);
  auto* unit = new QLabel(meta.unit, group);
  unit->setMinimumWidth(58);
  f->message = new QLabel(group);
  f->message->setWordWrap(true);
  f->message->setObjectName(qkey + QStringLiteral(".message"));
  f->message->setStyleSheet(QStringLiteral("color: #d32f2f;"));
  f->message->hide();
  grid->addWidget(label, row, 0);
  if (f->check) {
    auto* box = new QWidget(group);
    auto* h = new QHBoxLayout(box);
    h->setContentsMargins(0, 0, 0, 0);
    h->addWidget(f->check);
    h->addWidget(f->spin, 1);
    grid->addWidget(box, row, 1);
  } else {
    grid->addWidget(f->editor, row, 1);
  }
  grid->addWidget(unit, row, 2);
  grid->addWidget(f->message, row + 1, 0, 1, 3);
  fields_[key] = f;
}

void ParameterPanel::setValue(const std::string& key, double value) {
  auto it = fields_.find(key);
  if (it == fields_.end()) return;
  Field& f = *it->second;
  if (f.combo) {
    QSignalBlocker block(f.combo);
    f.combo->setCurrentIndex(static_cast<int>(std::lround(value)));
  } else {
    QSignalBlocker block(f.spin);
    if (f.check) {
      QSignalBlocker block_check(f.check);
      f.check->setChecked(!std::isnan(value));
      f.spin->setEnabled(!std::isnan(value));
      if (!std::isnan(value)) f.spin->setValue(value);
    } else if (f.spin->value() != value) {
      f.spin->setValue(value);
    }
  }
}

void ParameterPanel::setErrors(const std::map<std::string, std::string>& errors) {
  for (auto& [key, f] : fields_) {
    auto it = errors.find(key);
    markField(*f, it == errors.end() ? QString() : QString::fromStdString(it->second));
  }
  QStringList general;
  for (const auto& [key, message] : errors) {
    if (!fields_.count(key)) general << QString::fromStdString(message);
  }
  general_error_->setText(general.join(QLatin1Char('\n')));
  general_error_->setVisible(!general.isEmpty());
}

void ParameterPanel::markField(Field& f, const QString& message) {
  const bool invalid = !message.isEmpty();
  f.message->setText(QStringLiteral("⚠ ") + message);
  f.message->setVisible(invalid);
  QPalette pal = f.editor->parentWidget()->palette();
  if (invalid) {
    const QColor base = pal.color(QPalette::Base);
    const QColor tint =
        base.lightness() < 128 ? QColor(0x6a, 0x1b, 0x1b) : QColor(0xff, 0xd6, 0xd6);
    pal.setColor(QPalette::Base, tint);
  }
  f.editor->setPalette(pal);
  f.editor->setProperty("invalid", invalid);
}

QString ParameterPanel::errorText(const std::string& key) const {
  if (key.empty()) return general_error_->isVisibleTo(this) ? general_error_->text() : QString();
  auto it = fields_.find(key);
  if (it == fields_.end() || it->second->message->isHidden()) return {};
  return it->second->message->text().mid(2);
}

QWidget* ParameterPanel::editor(const std::string& key) const {
  auto it = fields_.find(key);
  return it == fields_.end() ? nullptr : it->second->editor;
}

int ParameterPanel::sessionOf(const std::string& key) {
  auto [it, inserted] = sessions_.try_emplace(key, 0);
  if (inserted) it->second = next_session_++;
  return it->second;
}

void ParameterPanel::newSession(const std::string& key) { sessions_[key] = next_session_++; }

bool ParameterPanel::eventFilter(QObject* watched, QEvent* event) {
  if (event->type() == QEvent::FocusIn || event->type() == QEvent::FocusOut) {
    const QVariant key = watched->property("paramKey");
    if (key.isValid()) newSession(key.toString().toStdString());
  }
  return QWidget::eventFilter(watched, event);
}

}  // namespace flexteach::ui
