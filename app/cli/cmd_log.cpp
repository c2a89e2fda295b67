#include "commands.hpp"

namespace flexteach::cli {

// Placeholder: replaced by the issue that builds this command.
void registerLog(CLI::App& app, Action& action) {
  CLI::App* cmd = app.add_subcommand("log", "Experiment log (SQLite) (not yet available)");
  cmd->callback([&action] {
    action = [] {
      return reportError(Error{ErrorCode::kUnsupported, "`log` is not built yet"});
    };
  });
}

}  // namespace flexteach::cli
