#include <iostream>

#include "executive/cli/commands.hpp"
#include "executive/cli/flag_checks.hpp"
#include "executive/replay/replay_page.hpp"

namespace pabt::cli {

void print_page_written(const std::filesystem::path& page, const executive::replay::PageStats& s,
                        std::ostream& out) {
  out << "  replay page: " << page.string() << " (" << (s.bytes + 512) / 1024
      << " KiB: " << s.pose_samples << " pose samples, " << s.ticks << " ticks, " << s.tree_versions
      << " tree versions";
  if (s.tree_versions_drawn < s.tree_versions) out << " (" << s.tree_versions_drawn << " drawn)";
  out << ", " << s.timeline_entries << " timeline entries";
  if (s.visual_links > 0) {
    out << ", " << s.visual_links << " links drawn from their visuals, " << s.meshes
        << " meshes of " << s.mesh_triangles << " triangles";
  }
  out << ")\n";
  for (const std::string& note : s.notes)
    out << "  note: " << note << "\n";
}

void add_replay_command(CLI::App& app, int& exit_code) {
  auto trace = std::make_shared<std::string>();
  auto page = std::make_shared<std::string>();
  auto options = std::make_shared<executive::replay::PageOptions>();
  auto scenario = std::make_shared<std::string>();
  CLI::App* cmd = app.add_subcommand(
      "replay",
      "Write the replay page of a trace: one HTML file that shows the world and the "
      "tree over time, offline");
  cmd->add_option("TRACE", *trace, "A trace written by pabt run --trace (JSON Lines)")->required();
  cmd->add_option("-o,--output", *page, "The page to write (HTML)")->required();
  cmd->add_option("--scenario", *scenario,
                  "The scenario the trace ran (its robot's URDF and packages): the robot is drawn "
                  "from its <visual> geometry, not only its collision shapes")
      ->check(CLI::ExistingFile);
  add_max_children_option(*cmd, options->max_tree_children);
  add_fold_finished_option(*cmd, options->fold_finished);
  cmd->footer(
      "Exit code: 0 written, 2 bad input (an unreadable trace, three.js or Graphviz "
      "missing).");
  cmd->callback([trace, page, options, scenario, &exit_code] {
    exit_code = guarded([&] {
      const executive::replay::ThreeJs three = executive::replay::load_three();
      if (!scenario->empty()) {
        const executive::Scenario s = load(*scenario, std::nullopt);
        std::string note;
        options->visuals = executive::replay::load_page_visuals(s.world.robot, note);
        if (!options->visuals) std::cerr << "pabt replay: no visuals: " << note << "\n";
      }
      print_page_written(
          *page, executive::replay::write_replay_page(*trace, *page, three, *options), std::cout);
      return kExitOk;
    });
  });
}

}  // namespace pabt::cli
