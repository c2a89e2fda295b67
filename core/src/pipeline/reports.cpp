#include "flexteach/pipeline/reports.hpp"

namespace flexteach::pipeline {

using nlohmann::json;

json planReport(const trajectory::Trajectory& tr) {
  json switches = json::array();
  for (const auto& s : tr.switches()) switches.push_back(s.t);
  json moves = json::array();
  for (const auto& m : tr.moves) {
    moves.push_back({{"distance", m.distance},
                     {"t_start", m.t_start},
                     {"duration", m.duration()},
                     {"kind", std::string(trajectory::profileKindName(m.kind))},
                     {"t_a", m.t_a},
                     {"t_c", m.t_c},
                     {"acceleration", m.acceleration},
                     {"peak_velocity", m.peak_velocity}});
  }
  return json{{"move_time", tr.move_time},
              {"samples", tr.size()},
              {"motion_samples", tr.motion_samples},
              {"T", tr.T},
              {"kind", std::string(trajectory::profileKindName(tr.kind))},
              {"peak_velocity", tr.peak_velocity},
              {"peak_acceleration", tr.peak_acceleration},
              {"switch_times", switches},
              {"moves", moves}};
}

}  // namespace flexteach::pipeline
