#include "executive/batch/resume.hpp"

#include <fstream>
#include <sstream>
#include <stdexcept>
#include <system_error>

namespace pabt::batch {

RunKey key_of(const ResultLine& line) {
  return {line.scenario, line.seed, line.executive, line.undisturbed};
}

RunKey key_of(const Job& job, const std::string& scenario) {
  return {scenario, job.seed, job.executive, job.undisturbed};
}

std::set<RunKey> runs_in_results(const std::filesystem::path& results) {
  std::set<RunKey> runs;
  std::error_code ec;
  if (!std::filesystem::exists(results, ec)) return runs;
  std::ifstream in(results, std::ios::binary);
  if (!in) throw std::runtime_error(results.string() + ": cannot read the results to resume");
  std::ostringstream buffer;
  buffer << in.rdbuf();
  const std::string text = buffer.str();
  in.close();

  const std::size_t complete = text.rfind('\n') == std::string::npos ? 0 : text.rfind('\n') + 1;
  std::size_t line_number = 0;
  for (std::size_t begin = 0; begin < complete;) {
    const std::size_t end = text.find('\n', begin);
    const std::string line = text.substr(begin, end - begin);
    begin = end + 1;
    ++line_number;
    if (line.find_first_not_of(" \t\r") == std::string::npos) continue;
    try {
      runs.insert(key_of(parse_result_line(line)));
    } catch (const std::exception& e) {
      throw std::runtime_error(results.string() + ":" + std::to_string(line_number) +
                               ": not a result line (" + e.what() + ")");
    }
  }
  if (complete < text.size()) {
    std::filesystem::resize_file(results, complete, ec);
    if (ec) {
      throw std::runtime_error(results.string() + ": cannot cut its torn last line (" +
                               ec.message() + ")");
    }
  }
  return runs;
}

std::vector<Job> jobs_not_in(const std::vector<Job>& jobs, const std::set<RunKey>& done,
                             const std::function<std::string(const Job&)>& scenario_name) {
  std::vector<Job> left;
  for (const Job& job : jobs) {
    if (!done.contains(key_of(job, scenario_name(job)))) left.push_back(job);
  }
  return left;
}

std::ofstream open_to_append(const std::filesystem::path& results) {
  std::ofstream file(results, std::ios::app);
  if (!file) throw std::runtime_error(results.string() + ": cannot append to the results");
  return file;
}

}  // namespace pabt::batch
