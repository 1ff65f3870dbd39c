#include "executive/cli/cli_support.hpp"

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <iomanip>
#include <iostream>
#include <ostream>
#include <stdexcept>

#include "executive/scenario_loader.hpp"
#include "planner/manipulation/manipulation_domain.hpp"
#include "world/robot_model.hpp"
#include "world/world_error.hpp"

namespace pabt::cli {

executive::Scenario load(const std::filesystem::path& file, std::optional<std::uint64_t> seed) {
  executive::LoadOptions options;
  options.seed = seed;
  for (const auto& p : planner::manipulation::manipulation_vocabulary()) {
    options.predicates.push_back({p.name, p.param_types});
  }
  options.arm_names = [](const std::filesystem::path& urdf, const world::PackageMap& packages) {
    const world::RobotModel robot = world::RobotModel::load(urdf, packages);  // outlives the loop
    std::vector<std::string> names;
    for (const auto& arm : robot.arms())
      names.push_back(arm.name);
    return names;
  };
  return executive::load_scenario(file, options);
}

std::vector<std::filesystem::path> scenario_files(const std::vector<std::string>& paths) {
  std::vector<std::filesystem::path> files;
  for (const std::string& p : paths) {
    const std::filesystem::path path(p);
    if (std::filesystem::is_directory(path)) {
      for (const auto& e : std::filesystem::recursive_directory_iterator(path)) {
        if (e.is_regular_file() && e.path().extension() == ".yaml") files.push_back(e.path());
      }
    } else {
      files.push_back(path);
    }
  }
  std::sort(files.begin(), files.end());
  return files;
}

std::ofstream open_output(const std::filesystem::path& file, std::string_view what) {
  if (file.has_parent_path()) {
    std::error_code ignored;  // a folder that cannot be made shows as the file not opening
    std::filesystem::create_directories(file.parent_path(), ignored);
  }
  errno = 0;
  std::ofstream out(file, std::ios::trunc);
  if (!out) {
    std::string message = file.string() + ": cannot write the " + std::string(what);
    if (errno != 0) message += " (" + std::string(std::strerror(errno)) + ")";
    throw std::runtime_error(message);
  }
  return out;
}

int guarded(const std::function<int()>& body) {
  try {
    return body();
  } catch (const executive::ScenarioError& e) {
    std::cerr << e.what() << "\n";
  } catch (const world::WorldError& e) {
    std::cerr << e.what() << "\n";
  } catch (const std::exception& e) {
    std::cerr << "pabt: error: " << e.what() << "\n";
  }
  return kExitBadInput;
}

void print_summary(const executive::RunReport& r, std::ostream& out) {
  out << r.scenario << ": ";
  switch (r.outcome) {
    case executive::Outcome::GoalReached:
      out << "goal reached";
      break;
    case executive::Outcome::Unachievable:
      out << "unachievable: "
          << (r.unachievable_condition ? r.unachievable_condition->to_string() : "?") << " ("
          << r.unachievable_reason << ")";
      break;
    case executive::Outcome::TimeLimit:
      out << "time limit reached, goal not reached";
      break;
  }
  out << "\n";
  const double rtf = r.wall_seconds > 0 ? r.sim_time / r.wall_seconds : 0.0;
  out << std::fixed << std::setprecision(1) << "  simulated " << r.sim_time << " s, wall "
      << std::setprecision(2) << r.wall_seconds << " s (" << std::setprecision(0) << rtf
      << "x real time), seed " << r.seed << "\n";
  out << "  ticks " << r.ticks << ", expansions " << r.planner.expansions << ", conflicts "
      << r.planner.conflicts << ", priority moves " << r.planner.priority_moves << ", resamples "
      << r.planner.resamples + r.planner.retries << ", motion plans " << r.motion_plans()
      << ", halts " << r.halts << ", tree " << r.tree_nodes << " nodes\n";
  if (r.executive == "replan") {
    std::size_t nodes = 0;
    for (const auto& p : r.plans)
      nodes += p.expanded_nodes;
    out << "  executive replan: full plans " << r.full_plans << " (" << r.plans.size()
        << " searches, " << nodes << " search nodes expanded, plan search CPU "
        << std::setprecision(1) << 1000.0 * r.planner.cpu_seconds << " ms)\n";
  }
  out << std::setprecision(1) << "  planning CPU " << 1000.0 * r.planning_cpu_seconds() << " ms\n";
  out.unsetf(std::ios::floatfield);
}

}  // namespace pabt::cli
