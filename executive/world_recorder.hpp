#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "bt/observer.hpp"
#include "bt/tree.hpp"
#include "executive/domain_binding.hpp"
#include "executive/scenario.hpp"
#include "executive/trace_writer.hpp"
#include "planner/manipulation/manipulation_context.hpp"
#include "world/simulation.hpp"

namespace pabt::executive {

/// Writes what the trace needs to show the world and the tree without the scenario file: a
/// `scene` line with the geometry (floor, furniture, regions, charger, object and mover shapes,
/// the robot's links and arms), `poses` lines with the world's state, `tree` lines with the
/// node table whenever the tree's structure changes, and `route` lines with the base route a
/// drive follows. docs/trace-format.md lists the fields.
///
/// Poses are sampled every 1/`poses_hz` simulated seconds (at the first tick at or after the
/// due time; 0 turns periodic samples off) and at every tick with an action start, end or
/// halt, an event or a fault, and at the end. Numbers are rounded (millimetres, milliradians,
/// 1e-4 for quaternions) so the file stays small; nothing depends on wall-clock time, so the
/// trace stays byte-identical per seed.
class WorldRecorder final : public StateRecorder {
 public:
  WorldRecorder(TraceWriter& trace, const world::Simulation& sim,
                const planner::manipulation::ManipulationContext& ctx, const bt::Tree& tree,
                double poses_hz);

  /// The scene line and the first sample (after the trace's start line).
  void start(const Scenario& scenario) override;
  /// Before a tick: the node table when the tree's structure changed since the last one.
  void before_tick() override;
  /// After the tick's own lines: the route a drive that started follows, and a pose sample
  /// when one is due or something happened.
  void end_tick() override;
  /// Something happened in the world (an event or a fault): sample at the next tick.
  void world_report() override { forced_ = true; }
  /// The last sample (before the trace's end line).
  void finish() override;

  void on_halt(const bt::Node& node) override;
  void on_action_start(const bt::Action& action) override;
  void on_action_end(const bt::Action& action, bt::Status result) override;

 private:
  void sample();

  TraceWriter& trace_;
  const world::Simulation& sim_;
  const planner::manipulation::ManipulationContext& ctx_;
  const bt::Tree& tree_;
  double poses_hz_;
  std::vector<std::size_t> drawn_links_;  // robot links with geometry, in the scene's order
  std::uint64_t next_sample_ = 0;         // index of the next periodic sample
  std::optional<double> last_sample_t_;
  bool forced_ = false;
  std::uint64_t tree_signature_ = 0;
  std::vector<std::string> started_drives_;  // places of drives started this tick
};

/// Why `literal` is false in the world now, where it can be read from the state without
/// planning (which object a gripper holds, where an object or the base is, what stands on the
/// route of `path_clear` — the sweep the condition itself makes —, how far a place is from an
/// arm's reach); empty otherwise.
std::string why_false(const planner::Literal& literal, const world::Simulation& sim,
                      planner::manipulation::ManipulationContext& ctx);

}  // namespace pabt::executive
