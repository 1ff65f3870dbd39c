#pragma once

#include <CLI/CLI.hpp>

#include "executive/cli/cli_support.hpp"
#include "executive/replay/replay_page.hpp"

namespace pabt::cli {

// Each adds one subcommand to `app`; when it runs, it sets `exit_code`.
void add_run_command(CLI::App& app, int& exit_code);
void add_validate_command(CLI::App& app, int& exit_code);
void add_test_command(CLI::App& app, int& exit_code);
void add_tree_commands(CLI::App& app, int& exit_code);  // `dot` and `export`
void add_batch_command(CLI::App& app, int& exit_code);
void add_summarize_command(CLI::App& app, int& exit_code);
void add_generate_command(CLI::App& app, int& exit_code);  // `generate rearrangement`
void add_replay_command(CLI::App& app, int& exit_code);
void add_render_command(CLI::App& app, int& exit_code);

/// The picture of `scenario`'s scene at simulated time `at` (`pabt render`, `pabt validate
/// --render`), written to `picture` (.svg or .png). Throws std::runtime_error "FILE: ..." when
/// `at` is past the scenario's time limit or the picture cannot be written.
void render_scenario(const executive::Scenario& scenario, double at,
                     const std::filesystem::path& picture);

/// The line `pabt run --html` and `pabt replay` print about the page they wrote.
void print_page_written(const std::filesystem::path& page,
                        const executive::replay::PageStats& stats, std::ostream& out);

}  // namespace pabt::cli
