#include "project_sections.hpp"

#include <nlohmann/json.hpp>

#include "flexteach/laplace/hosono.hpp"

namespace flexteach::io::detail {

using nlohmann::json;

namespace {

Result<void> parseArm(const json& value, arm::ArmParams& p, const std::string& path) {
  auto r = ObjectReader::make(value, path);
  if (!r) return fail(r.error());
  for (auto [key, field] : {std::pair{"E", &p.E},
                            {"rho", &p.rho},
                            {"b", &p.b},
                            {"h", &p.h},
                            {"l", &p.l},
                            {"c", &p.c},
                            {"M_p", &p.M_p},
                            {"J_p", &p.J_p},
                            {"gear_ratio", &p.gear_ratio}}) {
    if (auto x = r->number(key, *field); !x) return x;
  }
  return r->finish();
}

// `root`: the JSON path of the object holding the sections ("" or "axes[1]").
Result<void> parseTipMotion(const json& value, arm::TipMotion& t, const std::string& path,
                            const std::string& root) {
  auto r = ObjectReader::make(value, path);
  if (!r) return fail(r.error());
  std::string profile(arm::tipProfileName(t.profile));
  if (auto x = r->string("profile", profile); !x) return x;
  auto pr = arm::parseTipProfile(profile);
  if (!pr) return fail(pr.error().under(root));
  t.profile = *pr;
  if (auto x = r->optionalNumber("distance", t.distance); !x) return x;
  if (auto x = r->optionalNumber("j_max", t.j_max); !x) return x;
  for (auto [key, field] : {std::pair{"duration", &t.duration},
                            {"delay", &t.delay},
                            {"v_max", &t.v_max},
                            {"a_max", &t.a_max},
                            {"T", &t.T},
                            {"settle_time", &t.settle_time}}) {
    if (auto x = r->number(key, *field); !x) return x;
  }
  return r->finish();
}

Result<void> parseIlt(const json& value, arm::IltSettings& s, const std::string& path) {
  auto r = ObjectReader::make(value, path);
  if (!r) return fail(r.error());
  if (auto x = r->number("a", s.a); !x) return x;
  if (auto x = r->number("tolerance", s.tolerance); !x) return x;
  // The ranges of IltSettings::validate (ilt.k_max >= ilt.k is checked there).
  struct IntKey {
    const char* key;
    int* field;
    int lo, hi;
  };
  for (const IntKey& f :
       {IntKey{"k", &s.k, 1, laplace::kHosonoMaxTerms}, IntKey{"m", &s.m, 0, laplace::kHosonoMaxM},
        IntKey{"k_max", &s.k_max, 1, laplace::kHosonoMaxTerms},
        IntKey{"removed_poles", &s.removed_poles, 0, arm::kMaxRemovedPoles},
        IntKey{"modes", &s.modes, 1, arm::kMaxModes}}) {
    if (auto x = r->integer(f.key, *f.field, f.lo, f.hi); !x) return x;
  }
  auto a_child = r->child("adaptive");
  if (!a_child) return fail(a_child.error());
  if (const json* a = *a_child) {
    if (!a->is_boolean()) {
      return failAt(ErrorCode::kParse, r->pathOf("adaptive"),
                    r->pathOf("adaptive") + " must be true or false, got " + describeJson(*a));
    }
    s.adaptive = a->get<bool>();
  }
  return r->finish();
}

}  // namespace

Result<void> parseArmSections(ObjectReader& root, arm::ArmProject& out) {
  auto a_child = root.child("arm");
  if (!a_child) return fail(a_child.error());
  if (const json* a = *a_child) {
    if (auto x = parseArm(*a, out.arm, root.pathOf("arm")); !x) return x;
  }
  auto t_child = root.child("tip_motion");
  if (!t_child) return fail(t_child.error());
  if (const json* t = *t_child) {
    if (auto x = parseTipMotion(*t, out.tip_motion, root.pathOf("tip_motion"), root.path()); !x)
      return x;
  }
  auto i_child = root.child("ilt");
  if (!i_child) return fail(i_child.error());
  if (const json* i = *i_child) {
    if (auto x = parseIlt(*i, out.ilt, root.pathOf("ilt")); !x) return x;
  }
  return {};
}

void writeArmSections(const arm::ArmProject& in, json& root) {
  const arm::ArmParams& p = in.arm;
  root["arm"] = {{"E", p.E},     {"rho", p.rho}, {"b", p.b},
                 {"h", p.h},     {"l", p.l},     {"c", p.c},
                 {"M_p", p.M_p}, {"J_p", p.J_p}, {"gear_ratio", p.gear_ratio}};
  const arm::TipMotion& t = in.tip_motion;
  root["tip_motion"] = {{"profile", std::string(arm::tipProfileName(t.profile))},
                        {"duration", t.duration},
                        {"delay", t.delay},
                        {"distance", t.distance ? json(*t.distance) : json(nullptr)},
                        {"v_max", t.v_max},
                        {"a_max", t.a_max},
                        {"T", t.T},
                        {"settle_time", t.settle_time}};
  // Written only when set: projects without it keep their text and hash.
  if (t.j_max) root["tip_motion"]["j_max"] = *t.j_max;
  const arm::IltSettings& s = in.ilt;
  root["ilt"] = {{"a", s.a},
                 {"k", s.k},
                 {"m", s.m},
                 {"adaptive", s.adaptive},
                 {"tolerance", s.tolerance},
                 {"k_max", s.k_max},
                 {"removed_poles", s.removed_poles},
                 {"modes", s.modes}};
}

}  // namespace flexteach::io::detail
