#pragma once

// `battery_ok`'s hysteresis as state of its own, updated once per control step by the
// domain's tick (`ManipulationContext::advance`), so that the predicate's closures are pure
// reads: every condition node, the plan search and the run report see one answer, and no
// executive has to share a closure to keep them agreeing.

#include "planner/manipulation/domain_params.hpp"
#include "world/simulation.hpp"

namespace pabt::planner::manipulation {

/// Whether the battery is ok: at or above `DomainParams::battery_low`, and, once it has
/// dropped below that, only again when it is full. Without the hysteresis the recharge
/// subtree would be dropped the moment the level crossed the threshold, and the robot would
/// shuttle to the charger.
class BatteryMonitor {
 public:
  /// Reads the level the battery starts at.
  BatteryMonitor(const world::Simulation& sim, const DomainParams& params)
      : sim_(sim), params_(params) {
    update();
  }

  /// Reads the level now; called once per control step, after the world has moved.
  void update() {
    const double level = sim_.battery_level();
    if (level < params_.battery_low) low_ = true;
    if (low_ && level >= sim_.spec().battery.capacity - 1e-6) low_ = false;
  }

  bool ok() const { return !low_; }

 private:
  const world::Simulation& sim_;
  const DomainParams& params_;
  bool low_ = false;  ///< dropped below the low threshold, not yet full again
};

}  // namespace pabt::planner::manipulation
