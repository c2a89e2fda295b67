#pragma once
// Internal: the per-kind sections of a project file. The belt sections are in project_belt.cpp,
// the arm sections in project_arm.cpp (owned by the arm area's maintainers).

#include <nlohmann/json.hpp>

#include "flexteach/io/project.hpp"
#include "json_reader.hpp"

namespace flexteach::io::detail {

Result<void> parseBeltSections(ObjectReader& root, BeltProject& out);
void writeBeltSections(const BeltProject& in, nlohmann::json& root);

Result<void> parseArmSections(ObjectReader& root, arm::ArmProject& out);
void writeArmSections(const arm::ArmProject& in, nlohmann::json& root);

}  // namespace flexteach::io::detail
