#include <iostream>

#include "bt/dot_export.hpp"
#include "bt/xml_export.hpp"
#include "executive/cli/commands.hpp"
#include "executive/cli/flag_checks.hpp"
#include "executive/executive.hpp"

namespace pabt::cli {

namespace {

// Runs the scenario (unless only the initial tree is wanted) and hands the tree to `write`:
// the initial tree, or the tree after the last tick with that tick's statuses (as the final
// DOT snapshot has them; once the run has ended, the robot's halt leaves every node IDLE).
int with_tree(const std::string& file, bool initial,
              const std::function<void(const bt::Tree&, const std::string&)>& write) {
  const executive::Scenario s = load(file, std::nullopt);
  executive::RunOptions options;
  options.domain = &binding_for(s);
  options.on_final_tree = [&](const bt::Tree& t) { write(t, s.name); };
  executive::Executive exec(s, options);
  if (initial) {
    write(exec.tree(), s.name);
  } else {
    exec.run();
  }
  return kExitOk;
}

}  // namespace

void add_tree_commands(CLI::App& app, int& exit_code) {
  auto dot_file = std::make_shared<std::string>();
  auto initial = std::make_shared<bool>(false);
  auto max_children = std::make_shared<std::size_t>(bt::kDefaultMaxDotChildren);
  auto fold_finished = std::make_shared<bool>(true);
  CLI::App* dot = app.add_subcommand("dot", "Run a scenario and write its final tree as DOT");
  dot->add_option("FILE", *dot_file, "Scenario file")->required();
  dot->add_flag("--initial", *initial, "Write the initial tree instead (nothing is run)");
  add_max_children_option(*dot, *max_children);
  add_fold_finished_option(*dot, *fold_finished);
  dot->footer("Render with: pabt dot FILE | dot -Tsvg -o tree.svg");
  dot->callback([dot_file, initial, max_children, fold_finished, &exit_code] {
    exit_code = guarded([&] {
      return with_tree(*dot_file, *initial, [&](const bt::Tree& t, const std::string& name) {
        bt::write_dot(t, std::cout,
                      {.graph_name = name,
                       .title = name,
                       .show_ids = true,
                       .max_children = *max_children,
                       .fold_finished = *fold_finished});
      });
    });
  });

  auto xml_file = std::make_shared<std::string>();
  auto format = std::make_shared<std::string>("btcpp-xml");
  auto xml_initial = std::make_shared<bool>(false);
  CLI::App* exp = app.add_subcommand(
      "export", "Run a scenario and write its final tree as BehaviorTree.CPP v4 XML");
  exp->add_option("FILE", *xml_file, "Scenario file")->required();
  exp->add_option("--format", *format, "Output format")->check(CLI::IsMember({"btcpp-xml"}));
  exp->add_flag("--initial", *xml_initial, "Export the initial tree instead (nothing is run)");
  exp->callback([xml_file, format, xml_initial, &exit_code] {  // `format` outlives the parse
    exit_code = guarded([&] {
      return with_tree(*xml_file, *xml_initial, [&](const bt::Tree& t, const std::string& name) {
        bt::write_btcpp_xml(t, std::cout, {.tree_id = name});
      });
    });
  });
}

}  // namespace pabt::cli
