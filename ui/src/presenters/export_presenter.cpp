#include "flexteach/ui/presenters/export_presenter.hpp"

#include <QCoreApplication>
#include <QRegularExpression>
#include <QSettings>

#include "flexteach/pipeline/export_run.hpp"

namespace flexteach::ui {

namespace ex = io::exporting;

namespace {

constexpr int kPreviewLines = 40;

struct OptionLabel {
  std::string_view key;  // ExportParams member path, as the core's messages name it
  const char* label;     // the dialog's form label
};

// Longest keys first, so "cia402.torque_feedforward" is not read as "cia402.torque…".
constexpr OptionLabel kOptionLabels[] = {
    {"cia402.velocity_feedforward",
     QT_TRANSLATE_NOOP("ExportPresenter", "CiA 402 velocity feed-forward 0x60B1")},
    {"cia402.torque_feedforward",
     QT_TRANSLATE_NOOP("ExportPresenter", "CiA 402 torque feed-forward 0x60B2")},
    {"cia402.velocity_scale", QT_TRANSLATE_NOOP("ExportPresenter", "Velocity scale")},
    {"cia402.rated_torque", QT_TRANSLATE_NOOP("ExportPresenter", "Rated torque")},
    {"cia402.exponent", QT_TRANSLATE_NOOP("ExportPresenter", "CiA 402 0x60C2:02")},
    {"pvt.pmac_time_base", QT_TRANSLATE_NOOP("ExportPresenter", "PMAC PVT time steps")},
    {"pvt.segment_time", QT_TRANSLATE_NOOP("ExportPresenter", "PVT segment time")},
    {"counts_per_rev", QT_TRANSLATE_NOOP("ExportPresenter", "Counts per revolution")},
    {"pulley_radius", QT_TRANSLATE_NOOP("ExportPresenter", "Pulley radius")},
    {"galil.tm_us", QT_TRANSLATE_NOOP("ExportPresenter", "Galil TM")},
    {"gear_ratio", QT_TRANSLATE_NOOP("ExportPresenter", "Gear ratio")},
    {"format", QT_TRANSLATE_NOOP("ExportPresenter", "Format")},
    {"signal", QT_TRANSLATE_NOOP("ExportPresenter", "Signal")},
    {"cycle", QT_TRANSLATE_NOOP("ExportPresenter", "Controller cycle")},
    {"unit", QT_TRANSLATE_NOOP("ExportPresenter", "Unit")},
};

QString firstLines(const std::string& text, int lines) {
  std::size_t end = 0;
  for (int i = 0; i < lines; ++i) {
    const std::size_t nl = text.find('\n', end);
    if (nl == std::string::npos) return QString::fromStdString(text);
    end = nl + 1;
  }
  QString out = QString::fromStdString(text.substr(0, end));
  if (end < text.size()) out += QObject::tr("… (%1 more bytes)").arg(text.size() - end);
  return out;
}

QString totalsText(const ex::ExportSummary& s) {
  QStringList parts;
  parts << QObject::tr("%1 samples at %2 ms (T = %3 ms, resampling %4)")
               .arg(s.samples)
               .arg(s.cycle * 1e3, 0, 'g', 6)
               .arg(s.source_T * 1e3, 0, 'g', 6)
               .arg(QString::fromStdString(s.resampling));
  parts << QObject::tr("final value %1 %2")
               .arg(s.final_value, 0, 'g', 10)
               .arg(QString::fromStdString(s.unit));
  if (s.final_count) parts << QObject::tr("final count %1").arg(*s.final_count);
  if (s.peak_increment)
    parts << QObject::tr("peak increment %1 counts/cycle").arg(*s.peak_increment);
  if (s.max_remainder)
    parts << QObject::tr("max remainder %1 count").arg(*s.max_remainder, 0, 'g', 3);
  QString text = parts.join(QStringLiteral(" · "));
  for (const Warning& w : s.warnings) {
    text += QLatin1Char('\n') +
            QObject::tr("Warning: %1").arg(ExportPresenter::dialogMessage(w.message));
  }
  return text;
}

}  // namespace

QString ExportPresenter::optionLabel(std::string_view key) {
  for (const OptionLabel& o : kOptionLabels) {
    if (o.key == key) return QCoreApplication::translate("ExportPresenter", o.label);
  }
  Q_ASSERT_X(false, "ExportPresenter::optionLabel", "unknown export option key");
  return QString::fromUtf8(key.data(), static_cast<qsizetype>(key.size()));
}

QString ExportPresenter::dialogMessage(const std::string& core_message) {
  QString text = QString::fromStdString(core_message);
  // "(cia402.exponent / --cia-exponent changes 0x60C2:02)": the flag is the CLI's name.
  static const QRegularExpression flags(QStringLiteral(" / --[a-z0-9-]+"));
  text.remove(flags);
  // Dotted or snake_case keys are unambiguous; the plain words ("unit", "cycle", "signal",
  // "format") only where a message starts with them as the subject.
  for (const OptionLabel& o : kOptionLabels) {
    const QString key = QString::fromLatin1(o.key.data(), static_cast<qsizetype>(o.key.size()));
    const QString label = QCoreApplication::translate("ExportPresenter", o.label);
    if (key.contains(QLatin1Char('.')) || key.contains(QLatin1Char('_'))) {
      text.replace(
          QRegularExpression(QStringLiteral("(?<![A-Za-z0-9_.])") +
                             QRegularExpression::escape(key) + QStringLiteral("(?![A-Za-z0-9_])")),
          label);
    } else if (text.startsWith(key + QLatin1Char(' '))) {
      text.replace(0, key.size(), label);
    }
  }
  return text;
}

ExportPresenter::ExportPresenter(RunOutcome run, QObject* parent)
    : QObject(parent), run_(std::move(run)), params_(rememberedParams()) {
  if (run_.arm && params_.signal == ex::SignalKind::kTaught)
    params_.signal = ex::SignalKind::kMotor;
  if (!run_.arm && params_.signal == ex::SignalKind::kMotor)
    params_.signal = ex::SignalKind::kTaught;
  render();
}

ExportPresenter::ExportPresenter(DataSource source, QString name, QObject* parent)
    : QObject(parent),
      source_(std::move(source)),
      name_(std::move(name)),
      params_(rememberedParams()) {
  if (params_.signal == ex::SignalKind::kMotor) params_.signal = ex::SignalKind::kTaught;
  render();
}

void ExportPresenter::setParams(const ex::ExportParams& params) {
  params_ = params;
  render();
}

Result<ex::ExportData> ExportPresenter::data() const {
  if (source_) return source_(params_.signal);
  // The project as run, so the file's project hash is the run's, the log's and the report's.
  if (run_.project && run_.belt) {
    return pipeline::beltExportData(*run_.project, *run_.belt, params_.signal);
  }
  if (run_.project && run_.arm) {
    return pipeline::armExportData(*run_.project, *run_.arm, params_.signal);
  }
  return fail(ErrorCode::kInvalidArgument, "there is no valid run to export");
}

void ExportPresenter::render() {
  preview_ = {};
  auto d = data();
  if (!d) {
    preview_.error = dialogMessage(d.error().message);
  } else if (auto ok = params_.validate(); !ok) {
    preview_.error = dialogMessage(ok.error().message);
  } else {
    auto rendered = ex::makeExporter(params_.format)->render(*d, params_);
    if (rendered) {
      preview_.text = firstLines(rendered->text, kPreviewLines);
      preview_.totals = totalsText(rendered->summary);
      preview_.warned = !rendered->summary.warnings.empty();
    } else if (rendered.error().code == ErrorCode::kUnsupported) {
      preview_.text = tr("(binary file: no text preview)");
    } else {
      preview_.error = dialogMessage(rendered.error().message);
    }
  }
  emit previewChanged();
}

QString ExportPresenter::suggestedFileName() const {
  QString name = source_ ? name_
                         : QString::fromStdString(run_.belt  ? run_.belt->name
                                                  : run_.arm ? run_.arm->name
                                                             : "");
  name = name.simplified().replace(QRegularExpression(QStringLiteral("[^A-Za-z0-9._-]+")),
                                   QStringLiteral("-"));
  // "Soft belt (excitation)" → "Soft-belt-excitation", not "…-excitation-".
  name.remove(QRegularExpression(QStringLiteral("^[-.]+|[-.]+$")));
  if (name.isEmpty()) name = QStringLiteral("taught-data");
  return name + QString::fromLatin1(ex::makeExporter(params_.format)->extension().data());
}

Result<ex::ExportSummary> ExportPresenter::exportTo(const QString& path) {
  auto d = data();
  if (!d) return tl::unexpected(d.error());
  auto summary = ex::exportToFile(*d, params_, path.toStdString());
  if (summary) rememberParams(params_);
  return summary;
}

ex::ExportParams ExportPresenter::rememberedParams() {
  QSettings s;
  ex::ExportParams p;
  auto text = [&](const char* key) {
    return s.value(QStringLiteral("export/") + key).toString().toStdString();
  };
  if (auto f = ex::parseFormat(text("format"))) p.format = *f;
  if (auto u = ex::parseUnit(text("unit"))) p.unit = *u;
  if (auto k = ex::parseSignalKind(text("signal"))) p.signal = *k;
  p.counts_per_rev = s.value(QStringLiteral("export/counts_per_rev"), p.counts_per_rev).toDouble();
  p.gear_ratio = s.value(QStringLiteral("export/gear_ratio"), p.gear_ratio).toDouble();
  p.pulley_radius = s.value(QStringLiteral("export/pulley_radius"), p.pulley_radius).toDouble();
  p.invert = s.value(QStringLiteral("export/invert"), p.invert).toBool();
  if (s.contains(QStringLiteral("export/cycle")))
    p.cycle = s.value(QStringLiteral("export/cycle")).toDouble();
  if (s.contains(QStringLiteral("export/galil_tm_us")))
    p.galil.tm_us = s.value(QStringLiteral("export/galil_tm_us")).toDouble();
  p.galil.set_tm = s.value(QStringLiteral("export/galil_set_tm"), p.galil.set_tm).toBool();
  p.cia402.relative = s.value(QStringLiteral("export/cia402_relative"), p.cia402.relative).toBool();
  p.cia402.exponent = s.value(QStringLiteral("export/cia402_exponent"), p.cia402.exponent).toInt();
  p.cia402.velocity_feedforward =
      s.value(QStringLiteral("export/cia402_velocity_ff"), p.cia402.velocity_feedforward).toBool();
  p.cia402.velocity_scale =
      s.value(QStringLiteral("export/cia402_velocity_scale"), p.cia402.velocity_scale).toDouble();
  p.cia402.torque_feedforward =
      s.value(QStringLiteral("export/cia402_torque_ff"), p.cia402.torque_feedforward).toBool();
  p.cia402.rated_torque =
      s.value(QStringLiteral("export/cia402_rated_torque"), p.cia402.rated_torque).toDouble();
  if (auto b = ex::parsePmacTimeBase(text("pmac_time_base"))) p.pvt.pmac_time_base = *b;
  p.pvt.segment_time =
      s.value(QStringLiteral("export/pvt_segment_time"), p.pvt.segment_time).toDouble();
  return p;
}

void ExportPresenter::rememberParams(const ex::ExportParams& p) {
  QSettings s;
  s.setValue(QStringLiteral("export/format"), QString::fromLatin1(ex::formatName(p.format).data()));
  s.setValue(QStringLiteral("export/unit"), QString::fromLatin1(ex::unitName(p.unit).data()));
  s.setValue(QStringLiteral("export/signal"),
             QString::fromLatin1(ex::signalKindName(p.signal).data()));
  s.setValue(QStringLiteral("export/counts_per_rev"), p.counts_per_rev);
  s.setValue(QStringLiteral("export/gear_ratio"), p.gear_ratio);
  s.setValue(QStringLiteral("export/pulley_radius"), p.pulley_radius);
  s.setValue(QStringLiteral("export/invert"), p.invert);
  if (p.cycle) {
    s.setValue(QStringLiteral("export/cycle"), *p.cycle);
  } else {
    s.remove(QStringLiteral("export/cycle"));
  }
  if (p.galil.tm_us) s.setValue(QStringLiteral("export/galil_tm_us"), *p.galil.tm_us);
  s.setValue(QStringLiteral("export/galil_set_tm"), p.galil.set_tm);
  s.setValue(QStringLiteral("export/cia402_relative"), p.cia402.relative);
  s.setValue(QStringLiteral("export/cia402_exponent"), p.cia402.exponent);
  s.setValue(QStringLiteral("export/cia402_velocity_ff"), p.cia402.velocity_feedforward);
  s.setValue(QStringLiteral("export/cia402_velocity_scale"), p.cia402.velocity_scale);
  s.setValue(QStringLiteral("export/cia402_torque_ff"), p.cia402.torque_feedforward);
  s.setValue(QStringLiteral("export/cia402_rated_torque"), p.cia402.rated_torque);
  s.setValue(QStringLiteral("export/pmac_time_base"),
             QString::fromLatin1(ex::pmacTimeBaseName(p.pvt.pmac_time_base).data()));
  s.setValue(QStringLiteral("export/pvt_segment_time"), p.pvt.segment_time);
}

}  // namespace flexteach::ui
