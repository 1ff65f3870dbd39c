#include <iostream>

#include "executive/cli/commands.hpp"
#include "executive/scenario_loader.hpp"

namespace pabt::cli {

void add_validate_command(CLI::App& app, int& exit_code) {
  auto files = std::make_shared<std::vector<std::string>>();
  CLI::App* cmd = app.add_subcommand("validate", "Check scenario files without running them");
  cmd->add_option("FILE", *files, "Scenario files or folders")->required();
  cmd->footer("Prints FILE: ok for each valid file; exit code 2 if any is invalid.");
  cmd->callback([files, &exit_code] {
    exit_code = guarded([&] {
      const auto found = scenario_files(*files);
      if (found.empty()) {
        std::cerr << "pabt validate: no scenario files (*.yaml) in the given folders\n";
        return kExitBadInput;
      }
      int worst = kExitOk;
      for (const auto& file : found) {
        const int rc = guarded([&] {
          load(file, std::nullopt, executive::SceneChecks::WithReach);
          std::cout << file.string() << ": ok\n";
          return kExitOk;
        });
        worst = std::max(worst, rc);
      }
      return worst;
    });
  });
}

}  // namespace pabt::cli
