#include "project_sections.hpp"

namespace flexteach::io::detail {

using nlohmann::json;

// First version: the physical parameters of the "arm" section. The arm issue extends this with
// "tip_motion" and "ilt".
Result<void> parseArmSections(ObjectReader& root, arm::ArmProject& out) {
  if (const json* a = root.child("arm")) {
    auto r = ObjectReader::make(*a, "arm");
    if (!r) return fail(r.error());
    arm::ArmParams& p = out.arm;
    for (auto [key, field] :
         {std::pair{"E", &p.E}, {"rho", &p.rho}, {"b", &p.b}, {"h", &p.h}, {"l", &p.l},
          {"c", &p.c}, {"M_p", &p.M_p}, {"J_p", &p.J_p}, {"gear_ratio", &p.gear_ratio}}) {
      if (auto x = r->number(key, *field); !x) return x;
    }
    if (auto x = r->finish(); !x) return x;
  }
  return {};
}

void writeArmSections(const arm::ArmProject& in, json& root) {
  const arm::ArmParams& p = in.arm;
  root["arm"] = {{"E", p.E}, {"rho", p.rho}, {"b", p.b},     {"h", p.h},
                 {"l", p.l}, {"c", p.c},     {"M_p", p.M_p}, {"J_p", p.J_p},
                 {"gear_ratio", p.gear_ratio}};
}

}  // namespace flexteach::io::detail
