#include "commands.hpp"

namespace flexteach::cli {

// Placeholder until the belt pipeline lands (issue: belt drive end to end).
void registerBelt(CLI::App& app, Action& action) {
  CLI::App* cmd = app.add_subcommand("belt", "Belt drive pipeline (not yet available)");
  cmd->callback([&action] {
    action = [] {
      return reportError(Error{ErrorCode::kUnsupported, "the belt pipeline is not built yet"});
    };
  });
}

}  // namespace flexteach::cli
