#include "project_sections.hpp"

#include <nlohmann/json.hpp>

namespace flexteach::io::detail {

using nlohmann::json;

namespace {

Result<void> parseMoves(const json& value, std::vector<trajectory::MoveSpec>& out,
                        const std::string& path) {
  if (!value.is_array()) {
    return failAt(ErrorCode::kParse, path, path + " must be a list of moves or null");
  }
  out.clear();
  for (std::size_t i = 0; i < value.size(); ++i) {
    auto r = ObjectReader::make(value[i], path + "[" + std::to_string(i) + "]");
    if (!r) return fail(r.error());
    trajectory::MoveSpec m;
    if (!r->has("distance")) {
      return failAt(ErrorCode::kParse, r->pathOf("distance"),
                    r->pathOf("distance") + " is required");
    }
    if (auto x = r->number("distance", m.distance); !x) return x;
    if (auto x = r->optionalNumber("v_max", m.v_max); !x) return x;
    if (auto x = r->optionalNumber("a_max", m.a_max); !x) return x;
    if (auto x = r->number("dwell", m.dwell); !x) return x;
    if (auto x = r->optionalNumber("j_max", m.j_max); !x) return x;
    if (auto x = r->finish(); !x) return x;
    out.push_back(m);
  }
  return {};
}

// `root`: the JSON path of the object holding the sections ("" or "axes[1]"); the enum parsers
// name their fields from the section ("motion.profile").
Result<void> parseMotion(const json& value, trajectory::MotionParams& m, const std::string& path,
                         const std::string& root) {
  auto r = ObjectReader::make(value, path);
  if (!r) return fail(r.error());
  if (auto x = r->number("distance", m.distance); !x) return x;
  if (auto x = r->number("v_max", m.v_max); !x) return x;
  if (auto x = r->number("a_max", m.a_max); !x) return x;
  if (auto x = r->number("T", m.T); !x) return x;
  std::string profile(trajectory::profileModeName(m.profile));
  if (auto x = r->string("profile", profile); !x) return x;
  auto mode = trajectory::parseProfileMode(profile);
  if (!mode) return fail(mode.error().under(root));
  m.profile = *mode;
  if (auto x = r->number("settle_time", m.settle_time); !x) return x;
  if (auto x = r->optionalNumber("j_max", m.j_max); !x) return x;
  if (const json* moves = r->nullableChild("moves")) {
    if (auto x = parseMoves(*moves, m.moves, r->pathOf("moves")); !x) return x;
  }
  if (const json* lim = r->nullableChild("motor_limits")) {
    auto lr = ObjectReader::make(*lim, r->pathOf("motor_limits"));
    if (!lr) return fail(lr.error());
    if (auto x = lr->optionalNumber("velocity", m.motor_limits.velocity); !x) return x;
    if (auto x = lr->optionalNumber("acceleration", m.motor_limits.acceleration); !x) return x;
    if (auto x = lr->optionalNumber("torque", m.motor_limits.torque); !x) return x;
    if (auto x = lr->finish(); !x) return x;
  }
  return r->finish();
}

Result<void> parseCompensation(const json& value, compensation::CompensationParams& c,
                               const std::string& path, const std::string& root) {
  auto r = ObjectReader::make(value, path);
  if (!r) return fail(r.error());
  std::string method(compensation::methodName(c.method));
  if (auto x = r->string("method", method); !x) return x;
  auto m = compensation::parseMethod(method);
  if (!m) return fail(m.error().under(root));
  c.method = *m;
  if (auto x = r->number("gamma", c.gamma); !x) return x;
  std::string target(compensation::targetName(c.target));
  if (auto x = r->string("target", target); !x) return x;
  auto t = compensation::parseTarget(target);
  if (!t) return fail(t.error().under(root));
  c.target = *t;
  if (auto x = r->number("spike_window_gamma", c.spike_window_gamma); !x) return x;
  return r->finish();
}

json optionalToJson(const std::optional<double>& v) { return v ? json(*v) : json(nullptr); }

}  // namespace

Result<void> parseBeltSections(ObjectReader& root, BeltProject& out) {
  auto drive_child = root.child("drive");
  if (!drive_child) return fail(drive_child.error());
  if (const json* drive = *drive_child) {
    auto r = ObjectReader::make(*drive, root.pathOf("drive"));
    if (!r) return fail(r.error());
    belt::BeltParams& d = out.drive;
    for (auto [key, field] : {std::pair{"Kp", &d.Kp},
                              {"Kv", &d.Kv},
                              {"J_M", &d.J_M},
                              {"J_L", &d.J_L},
                              {"K_L", &d.K_L},
                              {"D_L", &d.D_L}}) {
      if (auto x = r->number(key, *field); !x) return x;
    }
    if (auto x = r->finish(); !x) return x;
  }
  auto motion_child = root.child("motion");
  if (!motion_child) return fail(motion_child.error());
  if (const json* motion = *motion_child) {
    if (auto x = parseMotion(*motion, out.motion, root.pathOf("motion"), root.path()); !x) return x;
  }
  auto comp_child = root.child("compensation");
  if (!comp_child) return fail(comp_child.error());
  if (const json* comp = *comp_child) {
    if (auto x =
            parseCompensation(*comp, out.compensation, root.pathOf("compensation"), root.path());
        !x) {
      return x;
    }
  }
  return parseExcitationSection(root, out.excitation);
}

void writeBeltSections(const BeltProject& in, json& root) {
  const belt::BeltParams& d = in.drive;
  root["drive"] = {{"Kp", d.Kp},   {"Kv", d.Kv},   {"J_M", d.J_M},
                   {"J_L", d.J_L}, {"K_L", d.K_L}, {"D_L", d.D_L}};
  const trajectory::MotionParams& m = in.motion;
  json motion = {{"distance", m.distance},
                 {"v_max", m.v_max},
                 {"a_max", m.a_max},
                 {"T", m.T},
                 {"profile", std::string(trajectory::profileModeName(m.profile))},
                 {"settle_time", m.settle_time},
                 {"j_max", optionalToJson(m.j_max)}};
  if (m.moves.empty()) {
    motion["moves"] = nullptr;
  } else {
    json moves = json::array();
    for (const auto& mv : m.moves) {
      moves.push_back({{"distance", mv.distance},
                       {"v_max", optionalToJson(mv.v_max)},
                       {"a_max", optionalToJson(mv.a_max)},
                       {"dwell", mv.dwell}});
      if (mv.j_max) moves.back()["j_max"] = *mv.j_max;
    }
    motion["moves"] = moves;
  }
  if (m.motor_limits.any()) {
    motion["motor_limits"] = {{"velocity", optionalToJson(m.motor_limits.velocity)},
                              {"acceleration", optionalToJson(m.motor_limits.acceleration)},
                              {"torque", optionalToJson(m.motor_limits.torque)}};
  } else {
    motion["motor_limits"] = nullptr;
  }
  root["motion"] = motion;
  const compensation::CompensationParams& c = in.compensation;
  root["compensation"] = {{"method", std::string(compensation::methodName(c.method))},
                          {"gamma", c.gamma},
                          {"target", std::string(compensation::targetName(c.target))},
                          {"spike_window_gamma", c.spike_window_gamma}};
  writeExcitationSection(in.excitation, root);
}

}  // namespace flexteach::io::detail
