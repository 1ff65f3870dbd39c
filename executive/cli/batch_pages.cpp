#include "executive/cli/batch_pages.hpp"

#include <iostream>

#include "executive/batch/batch_runner.hpp"

namespace pabt::cli {

FailedRunPages::FailedRunPages(const std::filesystem::path& dir) : dir_(dir) {
  if (dir_.empty()) return;
  three_ = executive::replay::load_three();
  std::filesystem::create_directories(trace_dir());
}

FailedRunPages::~FailedRunPages() {
  if (dir_.empty()) return;
  std::error_code ignored;
  std::filesystem::remove_all(trace_dir(), ignored);
}

std::filesystem::path FailedRunPages::trace_dir() const {
  return dir_.empty() ? dir_ : dir_ / ".traces";
}

void FailedRunPages::on_result(const batch::ResultLine& line) {
  if (dir_.empty()) return;
  const std::filesystem::path trace = batch::job_trace(trace_dir(), line.job);
  std::error_code ignored;
  if (line.outcome != "goal_reached" && std::filesystem::exists(trace)) {
    const std::string name = line.scenario + "-seed" + std::to_string(line.seed) + "-" +
                             line.executive + (line.undisturbed ? "-undisturbed" : "") + ".html";
    try {
      executive::replay::write_replay_page(trace, dir_ / name, *three_);
      ++pages_;
    } catch (const std::exception& e) {
      std::cerr << "pabt batch: no replay page for job " << line.job << ": " << e.what() << "\n";
    }
  }
  std::filesystem::remove(trace, ignored);
}

}  // namespace pabt::cli
