#pragma once
// Private to the .mat exporter: libmatio 1.5 ignores the results of its own fwrite calls, so on a
// full disk Mat_VarWrite and Mat_Close both report success while the file is cut short (found
// with a 256 KiB tmpfs). The exporter therefore checks the closed file before it replaces
// anything.

#include <filesystem>
#include <string>
#include <vector>

#include "flexteach/common/error.hpp"

namespace flexteach::io::exporting::detail {

// Checks that `file` (a closed MAT 5 file, to be renamed to `target`) is complete: its 128-byte
// header, then top-level data elements that tile the file exactly, one per variable, and that
// libmatio reads back the variable names `names` in that order. Errors: kIo naming `target` and
// the cause ("No space left on device" when its disk is full).
Result<void> verifyMatFile(const std::filesystem::path& file, const std::filesystem::path& target,
                           const std::vector<std::string>& names);

}  // namespace flexteach::io::exporting::detail
