#pragma once
// FlexTeach project files: versioned JSON (docs/design.md §2). Loading is strict: unknown keys are
// errors, missing optional keys take the documented defaults, and every value is validated; the
// message names the JSON path, the value and what is allowed.

#include <cstddef>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "flexteach/arm/arm_project.hpp"
#include "flexteach/belt/belt_params.hpp"
#include "flexteach/common/error.hpp"
#include "flexteach/compensation/compensation_params.hpp"
#include "flexteach/trajectory/motion_params.hpp"

namespace flexteach::io {

inline constexpr int kProjectFormatVersion = 1;

// kMulti: several decoupled axes moved together (P1 §4.3), see MultiProject.
enum class ProjectKind { kBelt, kArm, kMulti };
std::string_view projectKindName(ProjectKind kind);  // "belt", "arm", "multi"

struct BeltProject {
  belt::BeltParams drive;
  trajectory::MotionParams motion;
  compensation::CompensationParams compensation;
  [[nodiscard]] Result<void> validate() const;
};

// Configuration-dependent load inertia of a belt axis: J_L [kg·m²] over the axis position
// [rad] (the motor/load position the motion's distance is measured in, 0 at the start of the
// move), linearly interpolated between points and held constant beyond the ends.
struct LoadInertiaTable {
  std::vector<double> position;  // rad, strictly increasing, finite, at least 2 points
  std::vector<double> J_L;       // kg·m², > 0 and finite, one per position
  // `prefix` is the JSON path of the table ("axes[1].load_inertia_table"); the message names
  // the offending entry (e.g. "axes[1].load_inertia_table.J_L[2] must be > 0, got -1").
  [[nodiscard]] Result<void> validate(std::string_view prefix = "load_inertia_table") const;
  // J_L at `pos` [rad] (linear interpolation, clamped to the end values). Needs a valid table.
  [[nodiscard]] double at(double pos) const;
};

enum class AxisKind { kBelt, kArm };
std::string_view axisKindName(AxisKind kind);  // "belt", "arm"

// One axis of a multi-axis project: exactly the sections of a belt project (drive, motion,
// compensation) or of an arm project (arm, tip_motion, ilt).
struct AxisProject {
  std::string name;  // unique within the project, non-empty; used in exports and reports
  AxisKind kind = AxisKind::kBelt;
  BeltProject belt;                                    // used when kind == kBelt
  arm::ArmProject arm;                                 // used when kind == kArm
  std::optional<LoadInertiaTable> load_inertia_table;  // belt axes only
};

inline constexpr std::size_t kMaxAxes = 16;

// A multi-axis robot with decoupled joints: each axis has one move; they start together and
// finish together (pipeline/run_multi.hpp). Belt axes with a `motion.moves` sequence are rejected.
struct MultiProject {
  std::vector<AxisProject> axes;  // 1 … kMaxAxes
  // Errors name the JSON path: "axes[1].drive.K_L must be > 0 …", "axes[2].name … twice".
  [[nodiscard]] Result<void> validate() const;
};

struct Project {
  ProjectKind kind = ProjectKind::kBelt;
  std::string name = "Untitled";
  std::string notes;
  BeltProject belt;     // used when kind == kBelt
  arm::ArmProject arm;  // used when kind == kArm
  MultiProject multi;   // used when kind == kMulti
  [[nodiscard]] Result<void> validate() const;
};

// The single-axis project of axis `index` of a multi project (kind belt or arm, named
// "<project name> / <axis name>", the project's notes), as written in the file (not yet
// synchronised). Errors: kInvalidArgument when `project` is not multi or index is out of range.
Result<Project> axisProject(const Project& project, std::size_t index);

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
