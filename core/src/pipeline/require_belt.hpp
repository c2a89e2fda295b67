#pragma once
// The check every belt-only operation starts with, once: the error names the operation and the
// project's kind, with the field "kind".
#include <string>
#include <string_view>

#include "flexteach/common/error.hpp"
#include "flexteach/io/project.hpp"

namespace flexteach::pipeline::detail {

// kInvalidArgument "<what> needs a belt project, got kind "arm"" unless project is a belt project.
inline Result<void> requireBeltKind(const io::Project& project, std::string_view what) {
  if (project.kind == io::ProjectKind::kBelt) return {};
  return failAt(ErrorCode::kInvalidArgument, "kind",
                std::string(what) + " needs a belt project, got kind \"" +
                    std::string(io::projectKindName(project.kind)) + "\"");
}

}  // namespace flexteach::pipeline::detail
