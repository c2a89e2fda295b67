#include "commands.hpp"

namespace flexteach::cli {

// Placeholder: replaced by the issue that builds this command.
void registerIlt(CLI::App& app, Action& action) {
  CLI::App* cmd = app.add_subcommand("ilt", "Numerical inverse Laplace transform (not yet available)");
  cmd->callback([&action] {
    action = [] {
      return reportError(Error{ErrorCode::kUnsupported, "`ilt` is not built yet"});
    };
  });
}

}  // namespace flexteach::cli
