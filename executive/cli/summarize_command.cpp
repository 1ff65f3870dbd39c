#include <iostream>

#include "executive/batch/failure_table.hpp"
#include "executive/batch/summary.hpp"
#include "executive/batch/summary_plots.hpp"
#include "executive/cli/commands.hpp"

namespace pabt::cli {

void add_summarize_command(CLI::App& app, int& exit_code) {
  auto files = std::make_shared<std::vector<std::string>>();
  auto svg_dir = std::make_shared<std::string>();
  auto markdown = std::make_shared<bool>(false);
  CLI::App* cmd = app.add_subcommand(
      "summarize", "Tables (and SVG plots) per scenario and executive from batch results");
  cmd->add_option("RESULTS", *files, "JSON Lines files written by pabt batch (shards: any order)")
      ->required();
  cmd->add_option("--svg", *svg_dir,
                  "Write time_to_goal.svg and planning_cpu.svg into this folder");
  cmd->add_flag("--markdown", *markdown, "Print the tables as Markdown");
  cmd->footer("Exit code: 0, or 2 when a file cannot be read or holds a line that is no result.");
  cmd->callback([files, svg_dir, markdown, &exit_code] {
    exit_code = guarded([&] {
      const auto lines = batch::read_result_files(*files);
      if (lines.empty()) {
        std::cerr << "pabt summarize: no results in the given files\n";
        return kExitBadInput;
      }
      const batch::Summary summary = batch::summarize(lines);
      batch::print_summary(summary, std::cout, *markdown);
      batch::print_failure_classes(lines, std::cout, *markdown);
      if (!svg_dir->empty()) {
        for (const auto& p : batch::write_summary_plots(summary, *svg_dir))
          std::cout << "plot: " << p.string() << "\n";
      }
      return kExitOk;
    });
  });
}

}  // namespace pabt::cli
