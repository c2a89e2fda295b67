#pragma once
// FlexTeach project files: versioned JSON (DESIGN.md §2). Loading is strict: unknown keys are
// errors, missing optional keys take the documented defaults, and every value is validated; the
// message names the JSON path, the value and what is allowed.

#include <filesystem>
#include <string>
#include <string_view>

#include "flexteach/arm/arm_project.hpp"
#include "flexteach/belt/belt_params.hpp"
#include "flexteach/common/error.hpp"
#include "flexteach/compensation/compensation_params.hpp"
#include "flexteach/trajectory/motion_params.hpp"

namespace flexteach::io {

inline constexpr int kProjectFormatVersion = 1;

enum class ProjectKind { kBelt, kArm };
std::string_view projectKindName(ProjectKind kind);

struct BeltProject {
  belt::BeltParams drive;
  trajectory::MotionParams motion;
  compensation::CompensationParams compensation;
  [[nodiscard]] Result<void> validate() const;
};

struct Project {
  ProjectKind kind = ProjectKind::kBelt;
  std::string name = "Untitled";
  std::string notes;
  BeltProject belt;     // used when kind == kBelt
  arm::ArmProject arm;  // used when kind == kArm
  [[nodiscard]] Result<void> validate() const;
};

// Parses and validates a project from JSON text. Errors: kParse (malformed JSON, wrong types,
// unknown keys), kVersion (a newer format version), kInvalidArgument (a value out of range).
Result<Project> parseProject(std::string_view json_text);
// Reads a file and parses it; kIo when it cannot be read. Messages start with the file name.
Result<Project> loadProject(const std::filesystem::path& path);
// Canonical JSON text (sorted keys, 2-space indent, every field written, %.17g round trip).
std::string serializeProject(const Project& project);
// Writes atomically (temporary file in the same folder, then rename): a crash never leaves a
// half-written project. kIo on failure.
Result<void> saveProject(const Project& project, const std::filesystem::path& path);
// 64-bit FNV-1a of the canonical JSON, as 16 hex digits: identifies a project's content.
std::string projectHash(const Project& project);

// The embedded example projects (resources/examples/*.json, compiled in).
Project defaultProject();  // the belt paper's case (paper-belt.json)
struct ExampleProject {
  std::string_view file_name;
  std::string_view json;
};
const std::vector<ExampleProject>& embeddedExamples();

}  // namespace flexteach::io
