#pragma once
// The parameter panel, generated from the kind's metadata table: one row per field with its
// name and symbol, an editor, the unit, and room for the core's message when the value is
// invalid. Passive: it shows values and errors it is given and reports edits as signals.

#include <map>

#include <QString>
#include <string>

#include <QStringList>
#include <QWidget>

#include "flexteach/io/project.hpp"

class QComboBox;
class QGridLayout;
class QLabel;
class QVBoxLayout;

class QScrollArea;

namespace flexteach::ui {

struct ParamMeta;

class ParameterPanel : public QWidget {
  Q_OBJECT
 public:
  explicit ParameterPanel(QWidget* parent = nullptr);
  ~ParameterPanel() override;

  void setKind(io::ProjectKind kind);  // rebuilds the fields
  // Multi-axis projects: the axes to choose from ("base (belt)", …) and the one shown; an empty
  // list hides the chooser (single-axis projects).
  void setAxes(const QStringList& axes, int current);
  [[nodiscard]] QComboBox* axisBox() const { return axis_box_; }
  [[nodiscard]] io::ProjectKind kind() const { return kind_; }
  void setValue(const std::string& key, double value);  // NaN: an optional field not set
  // Marks these fields with their messages and clears all others; key "" is a general message.
  void setErrors(const std::map<std::string, std::string>& errors);
  [[nodiscard]] QString errorText(const std::string& key) const;
  // A note under a section's title (e.g. "Inverse Laplace (ILT)": what the last run used);
  // "" hides it. Kept across setKind for the section of that name.
  void setSectionNote(const QString& section, const QString& text);
  [[nodiscard]] QString sectionNote(const QString& section) const;
  // The editor of a field (a NumberSpinBox, QComboBox or, for optional fields, the spin box).
  [[nodiscard]] QWidget* editor(const std::string& key) const;
  // Wide enough for every field next to the vertical scroll bar: the dock cannot be made so
  // narrow that a field's right edge (digits, spin arrows) is under the scroll bar.
  [[nodiscard]] QSize minimumSizeHint() const override;
  [[nodiscard]] QSize sizeHint() const override;
  [[nodiscard]] QScrollArea* scrollArea() const { return scroll_; }

 signals:
  // The user changed a field. Edits with the same session form one undo step.
  void editRequested(const QString& key, double value, int session);
  void axisSelected(int axis);  // the user chose another axis of a multi-axis project

 protected:
  bool eventFilter(QObject* watched, QEvent* event) override;

 private:
  struct Field;
  void addField(const ParamMeta& meta, QWidget* group, QGridLayout* grid, int row);
  void markField(Field& field, const QString& message);
  int sessionOf(const std::string& key);
  void newSession(const std::string& key);

  io::ProjectKind kind_ = io::ProjectKind::kBelt;
  QWidget* axis_row_ = nullptr;
  QComboBox* axis_box_ = nullptr;
  QWidget* content_ = nullptr;
  QScrollArea* scroll_ = nullptr;
  QVBoxLayout* content_layout_ = nullptr;
  QLabel* general_error_ = nullptr;
  std::map<std::string, Field*> fields_;
  std::map<QString, QLabel*> notes_;       // of the sections on screen
  std::map<QString, QString> notes_text_;  // by section, also of sections not on screen
  std::map<std::string, int> sessions_;
  int next_session_ = 1;
};

}  // namespace flexteach::ui
