#include "commands.hpp"

namespace flexteach::cli {

// Placeholder: replaced by the issue that builds this command.
void registerArm(CLI::App& app, Action& action) {
  CLI::App* cmd = app.add_subcommand("arm", "Flexible arm pipeline (not yet available)");
  cmd->callback([&action] {
    action = [] {
      return reportError(Error{ErrorCode::kUnsupported, "`arm` is not built yet"});
    };
  });
}

}  // namespace flexteach::cli
