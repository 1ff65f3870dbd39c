#include "executive/cli/batch_pages.hpp"

#include <iostream>

#include "executive/batch/batch_runner.hpp"
#include "executive/scenario_loader.hpp"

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

std::optional<world::RobotVisuals> FailedRunPages::visuals_of(const std::string& file) {
  const auto known = visuals_.find(file);
  if (known != visuals_.end()) return known->second;
  std::optional<world::RobotVisuals> visuals;
  try {  // without them the page draws collision shapes: never a reason to write none
    std::string ignored;
    visuals =
        executive::replay::load_page_visuals(executive::load_scenario(file).world.robot, ignored);
  } catch (const std::exception&) {
  }
  visuals_.emplace(file, visuals);
  return visuals;
}

void FailedRunPages::on_result(const batch::ResultLine& line) {
  if (dir_.empty()) return;
  const std::filesystem::path trace = batch::job_trace(trace_dir(), line.job);
  std::error_code ignored;
  if (line.outcome != "goal_reached" && std::filesystem::exists(trace)) {
    const std::string name = line.scenario + "-seed" + std::to_string(line.seed) + "-" +
                             line.executive + (line.undisturbed ? "-undisturbed" : "") + ".html";
    try {
      executive::replay::PageOptions options;
      options.visuals = visuals_of(line.file);
      executive::replay::write_replay_page(trace, dir_ / name, *three_, options);
      ++pages_;
    } catch (const std::exception& e) {
      std::cerr << "pabt batch: no replay page for job " << line.job << ": " << e.what() << "\n";
    }
  }
  std::filesystem::remove(trace, ignored);
}

}  // namespace pabt::cli
