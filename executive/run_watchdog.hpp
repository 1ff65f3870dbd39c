#pragma once

// Bounds on a run's work, so that every scenario the loader accepts runs to a named outcome
// within bounded wall time: checked once before the run (the physics steps its rates ask for)
// and after every tick (wall time against simulated time). The loader refuses the bad numbers
// it knows of with their line and column; these are the run loop's own guarantee, whatever a
// file's numbers are.

#include <cstdint>
#include <functional>

#include "executive/scenario.hpp"
#include "executive/value_ranges.hpp"

namespace pabt::executive {

/// The most physics steps one run may ask for in all (the default 300 s at 240 Hz are 72 000;
/// 10^8 are about 116 simulated hours at 240 Hz). One tick's bound, kMaxStepsPerTick, is the
/// loader's (value_ranges.hpp).
inline constexpr double kMaxStepsPerRun = 1e8;

/// The physics steps each tick advances the world by, as the simulation counts them:
/// round((1 / tick_hz) / (1 / step_hz)).
double steps_per_tick(double tick_hz, double step_hz);

/// Throws ScenarioError naming the scenario's file when its numbers make a run with the
/// simulated-time limit `max_sim_time` unbounded or astronomically long: a rate or the limit
/// that is not a positive finite number; a tick that steps the world 0 times (a physics rate
/// below half the control rate: simulated time would never advance, no time limit would ever
/// be reached) or more than kMaxStepsPerTick times; more than kMaxStepsPerRun steps in all.
void check_run_is_bounded(const Scenario& scenario, double max_sim_time);

/// How much wall time a run may take: `grace_seconds` plus `per_sim_second` for each simulated
/// second. Generous on purpose (a loaded machine, a slow sanitizer build): it is there to end
/// a run that would never end, not to time runs. The library's runs take well under 1 wall
/// second per simulated second.
struct WatchdogBudget {
  double grace_seconds = 300.0;
  double per_sim_second = 60.0;
};

/// Watches a run between ticks: simulated time must advance at every step of the world, and
/// the wall time since the watchdog started must stay within the budget. A search that runs
/// inside one tick is bounded by its own limits (expansions, motion-query budgets), not here.
class RunWatchdog {
 public:
  /// Seconds on a monotonic clock; the default is std::chrono::steady_clock.
  using Clock = std::function<double()>;
  RunWatchdog(const Scenario& scenario, WatchdogBudget budget, Clock clock = {});

  /// Call after each step of the world with the simulated time then. Throws ScenarioError
  /// naming the file when simulated time did not advance since the last call, or when the wall
  /// time is past the budget for `sim_time`.
  void check(double sim_time);

 private:
  const Scenario& scenario_;
  WatchdogBudget budget_;
  Clock clock_;
  double started_ = 0.0;
  double last_sim_time_;
};

}  // namespace pabt::executive
