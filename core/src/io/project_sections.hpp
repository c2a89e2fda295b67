#pragma once
// Internal: the per-kind sections of a project file. The belt sections are in project_belt.cpp,
// the arm sections in project_arm.cpp (owned by the arm area's maintainers).

#include <nlohmann/json.hpp>

#include "flexteach/io/project.hpp"
#include "json_reader.hpp"

namespace flexteach::io::detail {

Result<void> parseBeltSections(ObjectReader& root, BeltProject& out);
void writeBeltSections(const BeltProject& in, nlohmann::json& root);

// The optional "excitation" section of a belt project (project_excitation.cpp).
Result<void> parseExcitationSection(ObjectReader& root, std::optional<ExcitationSection>& out);
void writeExcitationSection(const std::optional<ExcitationSection>& in, nlohmann::json& root);

Result<void> parseArmSections(ObjectReader& root, arm::ArmProject& out);
void writeArmSections(const arm::ArmProject& in, nlohmann::json& root);

// The "axes" of a multi-axis project (project_multi.cpp); validation is MultiProject::validate.
Result<void> parseMultiSections(ObjectReader& root, MultiProject& out);
void writeMultiSections(const MultiProject& in, nlohmann::json& root);

}  // namespace flexteach::io::detail
