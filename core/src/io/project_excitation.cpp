// The optional "excitation" section of a belt project: strict parsing (unknown keys, null and
// wrong types refused with their JSON path), canonical writing, validation.
#include <cmath>
#include <string>

#include "flexteach/common/validate.hpp"
#include "project_sections.hpp"

namespace flexteach::io {

using nlohmann::json;

std::string_view excitationBaseName(ExcitationBase base) {
  return base == ExcitationBase::kMove ? "move" : "rest";
}

Result<ExcitationBase> parseExcitationBase(std::string_view text) {
  if (text == "rest") return ExcitationBase::kRest;
  if (text == "move") return ExcitationBase::kMove;
  return failAt(ErrorCode::kInvalidArgument, "excitation.base",
                "excitation.base must be \"rest\" or \"move\", got \"" + std::string(text) + "\"");
}

namespace {
bool periodic(excitation::SignalKind k) {
  return k == excitation::SignalKind::kPrbs || k == excitation::SignalKind::kMultisine;
}
}  // namespace

Result<excitation::DesignParams> ExcitationSection::designParams(const belt::BeltParams& drive,
                                                                 double T) const {
  if (auto r = requireNonNegative("excitation.f_low_hz", f_low_hz, "Hz"); !r)
    return fail(r.error());
  if (auto r = requireNonNegative("excitation.f_high_hz", f_high_hz, "Hz"); !r) {
    return fail(r.error());
  }
  if (auto r = requireFinite("excitation.start_position", start_position, "rad"); !r) {
    return fail(r.error());
  }
  excitation::DesignParams d;
  excitation::SignalParams& s = d.signal;
  s.kind = kind;
  s.T = T;
  s.amplitude = amplitude;
  s.f_low_hz = f_low_hz;
  s.f_high_hz = f_high_hz;
  if (f_low_hz == 0.0 || f_high_hz == 0.0) {
    auto model = belt::makeBeltModel(drive);
    if (!model) return fail(model.error());
    auto band = excitation::defaultBand(*model, T);
    if (!band) {
      Error e = band.error().withContext(
          "excitation.f_low_hz/f_high_hz 0 (the default band around the belt mode)");
      if (e.field.empty())
        e.field = f_low_hz == 0.0 ? "excitation.f_low_hz" : "excitation.f_high_hz";
      return fail(std::move(e));
    }
    if (f_low_hz == 0.0) s.f_low_hz = band->f_low_hz;
    if (f_high_hz == 0.0) s.f_high_hz = band->f_high_hz;
  }
  s.duration_s = duration_s;
  s.fade_s = fade_s;
  s.prbs_order = prbs_order;
  s.divider = divider;
  s.period_samples = period_samples;
  s.periods = periods;
  d.margin = margin;
  if (auto r = d.validate(); !r) {
    // The period, the Nyquist limit and the sample counts follow from the servo period.
    const std::string& m = r.error().message;
    const bool timing = m.find("period") != std::string::npos ||
                        m.find("Nyquist") != std::string::npos ||
                        m.find("samples") != std::string::npos;
    if (!timing) return fail(r.error());
    return fail(Error{r.error().code,
                      m + " (at the servo period motion.T = " + formatNumber(T) + " s)",
                      r.error().field});
  }
  if (periodic(kind) && (discard_periods < 0 || discard_periods >= periods)) {
    return failAt(ErrorCode::kInvalidArgument, "excitation.discard_periods",
                  "excitation.discard_periods must be in [0, periods − 1 = " +
                      std::to_string(periods - 1) + "], got " + std::to_string(discard_periods));
  }
  return d;
}

namespace detail {

namespace {
// Every key present must have a value: null is refused (leave the key out for the default).
Result<void> refuseNull(const json& object, const std::string& path) {
  for (auto it = object.begin(); it != object.end(); ++it) {
    if (it->is_null()) {
      return failAt(
          ErrorCode::kParse, path + "." + it.key(),
          path + "." + it.key() + " must not be null (leave the key out for the default)");
    }
  }
  return {};
}

template <class Enum, class Parser>
Result<void> enumKey(ObjectReader& r, const char* key, Enum& out, std::string_view name,
                     Parser parse) {
  std::string text(name);
  if (auto x = r.string(key, text); !x) return x;
  auto v = parse(text);
  if (!v) return failAt(ErrorCode::kParse, r.pathOf(key), v.error().message);
  out = *v;
  return {};
}
}  // namespace

Result<void> parseExcitationSection(ObjectReader& root, std::optional<ExcitationSection>& out) {
  out.reset();
  if (!root.has("excitation")) return {};
  const std::string path = root.pathOf("excitation");
  const json* value = root.nullableChild("excitation");
  if (value == nullptr) {
    return failAt(ErrorCode::kParse, path,
                  path + " must be an object (leave it out for a project without one), got null");
  }
  auto reader = ObjectReader::make(*value, path);
  if (!reader) return fail(reader.error());
  if (auto x = refuseNull(*value, path); !x) return x;
  ObjectReader& r = *reader;
  ExcitationSection e;
  if (auto x = enumKey(r, "kind", e.kind, excitation::signalKindName(e.kind),
                       excitation::parseSignalKind);
      !x) {
    return x;
  }
  for (auto [key, field] : {std::pair{"f_low_hz", &e.f_low_hz},
                            {"f_high_hz", &e.f_high_hz},
                            {"duration_s", &e.duration_s},
                            {"amplitude", &e.amplitude},
                            {"margin", &e.margin},
                            {"fade_s", &e.fade_s},
                            {"start_position", &e.start_position}}) {
    if (auto x = r.number(key, *field); !x) return x;
  }
  for (auto [key, field] : {std::pair{"period_samples", &e.period_samples},
                            {"periods", &e.periods},
                            {"discard_periods", &e.discard_periods},
                            {"prbs_order", &e.prbs_order},
                            {"divider", &e.divider}}) {
    if (auto x = r.integer(key, *field); !x) return x;
  }
  if (auto x = enumKey(r, "base", e.base, excitationBaseName(e.base), parseExcitationBase); !x) {
    return x;
  }
  if (auto x = r.finish(); !x) return x;
  out = e;
  return {};
}

void writeExcitationSection(const std::optional<ExcitationSection>& in, json& root) {
  if (!in) return;  // absent stays absent: projects without the section keep their hash
  const ExcitationSection& e = *in;
  root["excitation"] = {{"kind", std::string(excitation::signalKindName(e.kind))},
                        {"f_low_hz", e.f_low_hz},
                        {"f_high_hz", e.f_high_hz},
                        {"duration_s", e.duration_s},
                        {"period_samples", e.period_samples},
                        {"periods", e.periods},
                        {"discard_periods", e.discard_periods},
                        {"amplitude", e.amplitude},
                        {"margin", e.margin},
                        {"prbs_order", e.prbs_order},
                        {"divider", e.divider},
                        {"fade_s", e.fade_s},
                        {"base", std::string(excitationBaseName(e.base))},
                        {"start_position", e.start_position}};
}

}  // namespace detail
}  // namespace flexteach::io
