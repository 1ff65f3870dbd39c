#pragma once

#include <filesystem>
#include <map>
#include <optional>
#include <string>

#include "executive/batch/result_line.hpp"
#include "executive/replay/replay_page.hpp"

namespace pabt::cli {

/// `pabt batch --html-dir DIR`: every run writes its trace under DIR/.traces/; a run that
/// missed its goal gets a replay page `DIR/<scenario>-seed<N>-<executive>.html` from it (a run
/// that reached it, none), and the traces are removed.
class FailedRunPages {
 public:
  /// An empty `dir` turns pages off. Reads three.js at once, so a missing package fails
  /// before the batch runs.
  explicit FailedRunPages(const std::filesystem::path& dir);
  ~FailedRunPages();
  FailedRunPages(const FailedRunPages&) = delete;
  FailedRunPages& operator=(const FailedRunPages&) = delete;

  /// The folder runs write their traces to (empty when pages are off).
  std::filesystem::path trace_dir() const;
  /// Writes the page of a run that missed its goal (a failure to write it is reported on
  /// standard error, the batch goes on) and removes the run's trace.
  void on_result(const batch::ResultLine& line);
  std::size_t pages() const { return pages_; }

 private:
  // The robot's visuals of a scenario file, loaded once per file (unset: none to draw).
  std::optional<world::RobotVisuals> visuals_of(const std::string& file);

  std::filesystem::path dir_;
  std::map<std::string, std::optional<world::RobotVisuals>> visuals_;
  std::optional<executive::replay::ThreeJs> three_;
  std::size_t pages_ = 0;
};

}  // namespace pabt::cli
