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
#include "flexteach/excitation/signals.hpp"
#include "flexteach/trajectory/motion_params.hpp"

namespace flexteach::io {

inline constexpr int kProjectFormatVersion = 1;

// kMulti: several decoupled axes moved together (P1 §4.3), see MultiProject.
enum class ProjectKind { kBelt, kArm, kMulti };
std::string_view projectKindName(ProjectKind kind);  // "belt", "arm", "multi"

// What the excitation is added to: the start position alone (the axis at rest) or the project's
// planned move (the objective r of `motion`, from 0) shifted by the start position.
enum class ExcitationBase { kRest, kMove };
std::string_view excitationBaseName(ExcitationBase base);  // "rest", "move"
Result<ExcitationBase> parseExcitationBase(std::string_view text);

// The optional "excitation" section of a belt project: the signal that measures the axis
// (pipeline/excitation_run.hpp). Keys as the fields; the signal's fields mean what
// excitation::SignalParams (excitation/signals.hpp) says, SI units, frequencies in Hz. The servo
// period is motion.T and the limits are motion.motor_limits.
struct ExcitationSection {
  excitation::SignalKind kind = excitation::SignalKind::kMultisine;
  double f_low_hz = 0.0;      // Hz; 0: the low end of excitation::defaultBand of the drive
  double f_high_hz = 0.0;     // Hz; 0: its high end
  double duration_s = 2.0;    // s, chirps
  int period_samples = 8192;  // multisine: samples per period (PRBS: (2^order − 1)·divider)
  int periods = 4;            // multisine, PRBS
  int discard_periods = 1;    // transient periods the FRF discards (0 … periods − 1)
  double amplitude = 0.0;     // rad; 0: the largest within motion.motor_limits
  double margin = 0.9;        // fraction of each limit the design may use, (0, 1]
  int prbs_order = 12;
  int divider = 1;
  double fade_s = 0.0;  // s, raised-cosine fade-in (chirps: and fade-out)
  ExcitationBase base = ExcitationBase::kRest;
  double start_position = 0.0;  // rad, added to the signal (and to the move)

  // The design inputs at servo period T with the band resolved (0 → defaultBand of `drive`).
  // Errors (kInvalidArgument, paths "excitation.<key>", the value and the allowed range):
  // defaultBand's when a band end is 0, excitation::DesignParams::validate (band above the
  // Nyquist frequency, a duration or period shorter than 1/f_low_hz, …), discard_periods outside
  // [0, periods − 1] for periodic kinds, a non-finite start_position or band end < 0.
  [[nodiscard]] Result<excitation::DesignParams> designParams(const belt::BeltParams& drive,
                                                              double T) const;
};

struct BeltProject {
  belt::BeltParams drive;
  trajectory::MotionParams motion;
  compensation::CompensationParams compensation;
  std::optional<ExcitationSection> excitation;  // absent: not written (the hash is unchanged)
  // The sections in order; the excitation's errors are those of ExcitationSection::designParams.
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
// Written with common::writeFileAtomically (temporary file in the same folder, checked writes,
// fsync, rename; mode kept, symlinks followed): a crash or a full disk never leaves a
// half-written project. Errors: kIo naming the file and the cause; the old file is unchanged.
Result<void> saveProject(const Project& project, const std::filesystem::path& path);
// The numeric field of `project` farthest from the built-in default of its key (the paper's
// cases), in decades or by sign, as "drive.K_L = 1e+308 (the default is 51.3)"; empty when every
// number equals its default. For messages about a computation that failed on absurd but valid
// values (a non-finite result): the field most likely to blame.
std::string mostUnusualField(const Project& project);

// 64-bit FNV-1a of the canonical JSON, as 16 hex digits: identifies a project's content.
// projectHash of a project already written as canonical JSON (serializeProject's text): how the
// experiment log hashes a stored project without parsing it.
std::string projectHashOfText(std::string_view canonical_json);
std::string projectHash(const Project& project);

// The embedded example projects (resources/examples/*.json, compiled in).
Project defaultProject();  // the belt paper's case (paper-belt.json)
struct ExampleProject {
  std::string_view file_name;
  std::string_view json;
};
const std::vector<ExampleProject>& embeddedExamples();

}  // namespace flexteach::io
