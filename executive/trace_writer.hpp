#pragma once

#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "bt/observer.hpp"
#include "bt/tree.hpp"
#include "executive/run_report.hpp"

namespace pabt::executive {

// clang-format off
/// Writes a run as JSON Lines, one event per line, in the order things happened:
///
/// | `type` | fields |
/// |---|---|
/// | `start` | scenario, seed, tick_hz |
/// | `scene` | floor, furniture, regions, charger, objects, movers, robot (world_recorder.hpp) |
/// | `tree` | t, nodes: [[id, parent, kind, name(, label)]] (whenever the structure changes) |
/// | `poses` | t, base, joints, links, objects, movers, held, battery (world_recorder.hpp) |
/// | `route` | t, place, path: [[x, y, theta]] (the route a drive that started follows) |
/// | `tick` | t, tick, result, nodes: [[id, "S"/"F"/"R"], …] (every ticked node, children first) |
/// | `halt` | t, id, name, reason (a running node preempted: "goal achieved" or "preempted") |
/// | `action_start`, `action_end` | t, id, name, result, reason |
/// | `expansion` | t, condition, why, node, subtree, depth, alternatives, path, tree_size, duplicate |
/// | `conflict` | t, condition, action, deleted, blocked_by, resolved, moves: [[kind, unit, parent, index]] |
/// | `resample`, `retry` | t, action, reason |
/// | `unachievable` | t, condition, reason |
/// | `plan` | t, plan (1, 2, …), reason, length, expansions, nodes, steps: [names] (the replanning baseline: one line per complete plan) |
/// | `event`, `fault` | t, name, kind, description |
/// | `end` | t, outcome, ticks, expansions |
///
/// Nothing measured in wall-clock or CPU time goes into the trace, so the same scenario and
/// seed give a byte-identical file (timings are in the run report). docs/trace-format.md
/// documents every field.
// clang-format on
class TraceWriter {
 public:
  /// A time as the trace writes it: rounded to the microsecond, finer than any step of the
  /// world, so that 102.9 reads 102.9 and not 102.89999999999999.
  static double time(double t) { return std::round(t * 1e6) / 1e6 + 0.0; }

  /// An empty path writes nothing (every call is then cheap).
  explicit TraceWriter(const std::filesystem::path& path);
  bool enabled() const { return out_ != nullptr; }

  void start(const std::string& scenario, std::uint64_t seed, double tick_hz);
  void tick(double t, std::uint64_t tick, bt::Status result,
            const std::vector<std::pair<bt::NodeId, bt::Status>>& nodes);
  void halt(double t, const bt::Node& node, const std::string& reason);
  void action(double t, const ActionEvent& e, bt::NodeId id);
  void refinement(double t, const planner::RefineResult& r);
  /// The baseline's `number`-th complete plan.
  void plan(std::size_t number, const PlanRecord& p);
  void world_event(const world::Report& r);
  void end(double t, Outcome outcome, std::uint64_t ticks, std::size_t expansions);
  /// A line built elsewhere (world_recorder.hpp: scene, tree, poses, route).
  void raw(const std::string& json);
  /// Says why a condition an expansion replaced was false (empty: unknown); the `why` field.
  void set_explainer(std::function<std::string(const planner::Literal&)> explain) {
    explain_ = std::move(explain);
  }

 private:
  void line(const std::string& json);
  std::unique_ptr<std::ofstream> out_;
  std::filesystem::path path_;  ///< for the error when a write fails (a full disk)
  std::function<std::string(const planner::Literal&)> explain_;
};

}  // namespace pabt::executive
