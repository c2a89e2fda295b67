#pragma once
// Atomic file writes: the content goes to a temporary file in the target's folder, which is
// renamed over the target only when complete. On any failure the temporary file is removed and
// an existing target is left untouched.

#include <filesystem>
#include <functional>
#include <string_view>

#include "flexteach/common/error.hpp"

namespace flexteach::io::exporting {

// Calls `produce(tmp)` to create the temporary file `tmp`, then renames it to `path`.
// Errors: whatever `produce` returns, kIo when the rename fails.
Result<void> writeAtomically(
    const std::filesystem::path& path,
    const std::function<Result<void>(const std::filesystem::path&)>& produce);
// Writes `text` atomically. Errors: kIo (cannot create, write error, rename).
Result<void> writeTextAtomically(const std::filesystem::path& path, std::string_view text);

}  // namespace flexteach::io::exporting
