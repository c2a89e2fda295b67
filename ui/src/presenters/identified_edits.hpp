#pragma once
// The project edits that apply a fitted model (Identify, Frequency Response → Use … Model): one
// per identified parameter, each rounded to what its standard error says is known
// (roundToUncertainty: at most SE/20 from the fit), so the fields show "0.60012", not 10 digits
// of noise.

#include <string>
#include <utility>
#include <vector>

#include "flexteach/common/validate.hpp"
#include "flexteach/identification/identify_belt.hpp"

namespace flexteach::ui {

inline std::vector<std::pair<std::string, double>> identifiedEdits(
    const std::vector<identification::IdentifiedParam>& identified) {
  std::vector<std::pair<std::string, double>> edits;
  for (const auto& p : identified) {
    edits.emplace_back("drive." + std::string(identification::beltParamName(p.param)),
                       roundToUncertainty(p.value, p.std_error));
  }
  return edits;
}

}  // namespace flexteach::ui
