#include "flexteach/io/project.hpp"

#include <cstdint>
#include <cstdio>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "embedded_examples.hpp"
#include "flexteach/common/atomic_file.hpp"
#include "flexteach/common/fnv1a.hpp"
#include "project_sections.hpp"

namespace flexteach::io {

using nlohmann::json;

std::string_view projectKindName(ProjectKind kind) {
  switch (kind) {
    case ProjectKind::kArm:
      return "arm";
    case ProjectKind::kMulti:
      return "multi";
    case ProjectKind::kBelt:
      break;
  }
  return "belt";
}

Result<void> BeltProject::validate() const {
  if (auto r = drive.validate(); !r) return r;
  if (auto r = motion.validate(); !r) return r;
  if (auto r = compensation.validate(); !r) return r;
  if (excitation) {
    if (auto r = excitation->designParams(drive, motion.T); !r) return fail(r.error());
  }
  return {};
}

Result<void> Project::validate() const {
  switch (kind) {
    case ProjectKind::kArm:
      return arm.validate();
    case ProjectKind::kMulti:
      return multi.validate();
    case ProjectKind::kBelt:
      break;
  }
  return belt.validate();
}

namespace {
// "version": an integer; one above kProjectFormatVersion (any size: 4294967297 is not 1) is
// kVersion, anything else that is not 1 is kParse.
Result<void> readVersion(detail::ObjectReader& r) {
  auto v = r.child("version");
  if (!v) return fail(v.error());
  if (!*v) return failAt(ErrorCode::kParse, "version", "version is required (1)");
  const json& j = **v;
  if (!j.is_number_integer()) {
    return failAt(ErrorCode::kParse, "version",
                  "version must be the integer 1, got " + detail::describeJson(j));
  }
  if (j.is_number_unsigned() && j.get<std::uint64_t>() > kProjectFormatVersion) {
    return failAt(ErrorCode::kVersion, "version",
                  "version " + j.dump() + " is newer than this FlexTeach reads (" +
                      std::to_string(kProjectFormatVersion) + ")");
  }
  if (!(j.is_number_unsigned() && j.get<std::uint64_t>() >= 1)) {
    return failAt(ErrorCode::kParse, "version", "version must be 1, got " + j.dump());
  }
  return {};
}
}  // namespace

Result<Project> parseProject(std::string_view json_text) {
  auto parsed = detail::parseStrictJson(json_text);
  if (!parsed) return fail(parsed.error());
  const json& root = *parsed;
  auto reader = detail::ObjectReader::make(root, "");
  if (!reader) return fail(reader.error());
  detail::ObjectReader& r = *reader;

  std::string format;
  if (auto x = r.string("format", format); !x) return fail(x.error());
  if (format != "flexteach-project") {
    return failAt(
        ErrorCode::kParse, "format",
        "format must be \"flexteach-project\", got \"" + format + "\" (not a project file)");
  }
  if (auto x = readVersion(r); !x) return fail(x.error());
  Project p;
  std::string kind = "belt";
  if (auto x = r.string("kind", kind); !x) return fail(x.error());
  if (kind == "belt") {
    p.kind = ProjectKind::kBelt;
  } else if (kind == "arm") {
    p.kind = ProjectKind::kArm;
  } else if (kind == "multi") {
    p.kind = ProjectKind::kMulti;
  } else {
    return failAt(ErrorCode::kParse, "kind",
                  "kind must be \"belt\", \"arm\" or \"multi\", got \"" + kind + "\"");
  }
  if (auto x = r.string("name", p.name); !x) return fail(x.error());
  if (auto x = r.string("notes", p.notes); !x) return fail(x.error());
  auto sections = p.kind == ProjectKind::kBelt  ? detail::parseBeltSections(r, p.belt)
                  : p.kind == ProjectKind::kArm ? detail::parseArmSections(r, p.arm)
                                                : detail::parseMultiSections(r, p.multi);
  if (!sections) return fail(sections.error());
  if (auto x = r.finish(); !x) return fail(x.error());
  if (auto x = p.validate(); !x) return fail(x.error());
  return p;
}

Result<Project> loadProject(const std::filesystem::path& path) {
  std::error_code ec;
  const auto status = std::filesystem::status(path, ec);
  if (std::filesystem::exists(status) && !std::filesystem::is_regular_file(status)) {
    return fail(ErrorCode::kIo, path.string() +
                                    ": is not a regular file (a folder, device or FIFO); give "
                                    "the project's .json file");
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) return fail(ErrorCode::kIo, path.string() + ": cannot open the file for reading");
  std::ostringstream ss;
  ss << in.rdbuf();
  if (in.bad()) return fail(ErrorCode::kIo, path.string() + ": read error");
  auto p = parseProject(ss.str());
  if (!p) return fail(p.error().withContext(path.string()));
  return p;
}

std::string serializeProject(const Project& project) {
  json root;  // nlohmann::json sorts object keys: the text is canonical
  root["format"] = "flexteach-project";
  root["version"] = kProjectFormatVersion;
  root["kind"] = std::string(projectKindName(project.kind));
  root["name"] = project.name;
  if (!project.notes.empty()) root["notes"] = project.notes;
  if (project.kind == ProjectKind::kBelt) {
    detail::writeBeltSections(project.belt, root);
  } else if (project.kind == ProjectKind::kArm) {
    detail::writeArmSections(project.arm, root);
  } else {
    detail::writeMultiSections(project.multi, root);
  }
  return root.dump(2) + "\n";
}

Result<void> saveProject(const Project& project, const std::filesystem::path& path) {
  return common::writeFileAtomically(path, serializeProject(project));
}

// FNV-1a from 1469598103934665603, not the standard offset basis (a digit short): the hashes
// already stored in logs and taught-data files were made this way, so it stays.
std::string projectHashOfText(std::string_view canonical_json) {
  constexpr std::uint64_t kProjectHashBasis = 1469598103934665603ULL;
  char buf[17];
  std::snprintf(
      buf, sizeof buf, "%016llx",
      static_cast<unsigned long long>(common::fnv1a64(canonical_json, kProjectHashBasis)));
  return buf;
}

std::string projectHash(const Project& project) {
  return projectHashOfText(serializeProject(project));
}

const std::vector<ExampleProject>& embeddedExamples() {
  static const std::vector<ExampleProject> examples = [] {
    std::vector<ExampleProject> v;
    for (const auto& e : detail::kEmbeddedExamples) v.push_back({e.first, e.second});
    return v;
  }();
  return examples;
}

Project defaultProject() {
  for (const auto& e : embeddedExamples()) {
    if (e.file_name == "paper-belt.json") {
      auto p = parseProject(e.json);
      if (p) return *p;
    }
  }
  return Project{};  // the built-in defaults equal the paper's case
}

}  // namespace flexteach::io
