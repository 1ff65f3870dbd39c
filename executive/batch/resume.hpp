#pragma once

// `pabt batch --resume`: which runs a results file already holds, so that a batch cut short
// (a cluster job's time limit, Ctrl-C, a crash of the machine) runs only the rest.

#include <compare>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <functional>
#include <set>
#include <string>
#include <vector>

#include "executive/batch/job_list.hpp"
#include "executive/batch/result_line.hpp"

namespace pabt::batch {

/// What makes two runs the same run for --resume: the scenario's name, the seed, the executive
/// and the twin flag. Not the file's path, so that a batch can be resumed from another folder
/// or with the files given another way.
struct RunKey {
  std::string scenario;
  std::uint64_t seed = 0;
  std::string executive;
  bool undisturbed = false;
  auto operator<=>(const RunKey&) const = default;
};

RunKey key_of(const ResultLine& line);
/// The key of `job`, whose scenario is named `scenario` (JobInfo::scenario).
RunKey key_of(const Job& job, const std::string& scenario);

/// The runs `results` holds, error lines included (a run that crashed or timed out is not run
/// again; delete its line to run it again). A file that does not exist holds none. A last line
/// without its newline, what a batch killed while writing leaves, is cut off the file: its run
/// runs again and the lines appended start on a line of their own. Throws std::runtime_error
/// "FILE:LINE: not a result line (why)" for any other line that does not parse, and
/// "FILE: cannot read ..." when the file cannot be read or cut.
std::set<RunKey> runs_in_results(const std::filesystem::path& results);

/// The jobs, in order, whose run is not in `done`; `scenario_name` names a job's scenario
/// (the batch loads its file for that, as it does before running it).
std::vector<Job> jobs_not_in(const std::vector<Job>& jobs, const std::set<RunKey>& done,
                             const std::function<std::string(const Job&)>& scenario_name);

/// Opens the results file to append to it (made when missing). Throws std::runtime_error
/// "FILE: cannot append to the results" when it cannot.
std::ofstream open_to_append(const std::filesystem::path& results);

}  // namespace pabt::batch
