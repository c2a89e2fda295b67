#include "commands.hpp"

namespace flexteach::cli {

// Placeholder: replaced by the issue that builds this command.
void registerExport(CLI::App& app, Action& action) {
  CLI::App* cmd = app.add_subcommand("export", "Export taught data to motion controllers (not yet available)");
  cmd->callback([&action] {
    action = [] {
      return reportError(Error{ErrorCode::kUnsupported, "`export` is not built yet"});
    };
  });
}

}  // namespace flexteach::cli
