#pragma once

// Checks of the command line's numbers, as CLI11 validators: each reads the text as written
// (CLI11's own conversions take "nan" and "inf", wrap "-1" into an unsigned, and saturate
// numbers too large), and refuses it with the range, so that the error names the flag and
// the values it takes.

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

namespace pabt::cli {

/// `--domain-plugin PATH` (repeatable) into `paths`, for the subcommands that load scenarios:
/// the libraries whose domains scenario files may name (cli_support.hpp, load_domain_plugins).
void add_domain_plugin_option(CLI::App& cmd, std::vector<std::string>& paths);

/// A finite decimal number in (0, max].
CLI::Validator positive_up_to(double max);

/// A finite decimal number in [min, max].
CLI::Validator number_in(double min, double max);

/// A decimal integer in [min, max].
CLI::Validator integer_in(std::int64_t min, std::int64_t max);

/// `--max-children N`: how wide a node of a drawn tree may be before its children are folded
/// (bt::DotOptions::max_children; 0: never), an integer in [0, 100000].
void add_max_children_option(CLI::App& cmd, std::size_t& max_children);
/// `--no-fold-finished`: draw finished subtrees node by node (bt::DotOptions::fold_finished,
/// on by default in `pabt dot` and on the replay page), which sets `fold_finished` false.
void add_fold_finished_option(CLI::App& cmd, bool& fold_finished);

/// A seed: a decimal integer in [0, 2^64 - 1].
CLI::Validator seed_value();

/// "pabt: unknown command 'frobnicate' (did you mean 'run'?; commands: run, ...)" when the
/// first argument is neither an option nor one of `app`'s subcommands (CLI11 would only say
/// "A subcommand is required").
std::optional<std::string> unknown_subcommand(const CLI::App& app, int argc, char** argv);

/// `text` for a message: as written, but at most 40 characters.
std::string shown(const std::string& text);

}  // namespace pabt::cli
