#pragma once

// What the `pabt` subcommands share: loading scenarios with the built-in domain's vocabulary
// and the world's URDF reader, printing errors and summaries, and the exit codes.

#include <filesystem>
#include <fstream>
#include <functional>
#include <iosfwd>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "executive/run_report.hpp"
#include "executive/scenario.hpp"
#include "executive/scene_check.hpp"

namespace pabt::cli {

/// Exit codes of every subcommand.
inline constexpr int kExitOk = 0;          ///< goal reached / all passed / valid
inline constexpr int kExitNotReached = 1;  ///< the goal was not reached / a test failed
inline constexpr int kExitBadInput = 2;    ///< a file could not be read or is invalid

/// Loads a scenario for the CLI: goals checked against the manipulation domain's predicates,
/// arm names against the robot's URDF, the scene by executive::check_scene (`checks`: the
/// reach check for `pabt validate` only). Throws executive::ScenarioError.
executive::Scenario load(const std::filesystem::path& file, std::optional<std::uint64_t> seed,
                         executive::SceneChecks checks = executive::SceneChecks::Cheap);

/// Every `.yaml` file under the given files and folders (folders recursively), sorted.
std::vector<std::filesystem::path> scenario_files(const std::vector<std::string>& paths);

/// Runs `body`, turning the errors of bad input into one line on standard error and exit code 2:
/// scenario errors (`FILE:LINE:COLUMN: message`), world errors (a URDF the world cannot
/// simulate: `FILE: part: message`), and any other error with its message.
int guarded(const std::function<int()>& body);

/// Opens `file` for writing, truncated, creating its folder when missing (as `--trace` and
/// `--dot-dir` do). Throws std::runtime_error "FILE: cannot write the WHAT (reason)" when it
/// cannot: callers open before a long run, not after it.
std::ofstream open_output(const std::filesystem::path& file, std::string_view what);

/// The short summary `pabt run` prints.
void print_summary(const executive::RunReport& report, std::ostream& out);

}  // namespace pabt::cli
