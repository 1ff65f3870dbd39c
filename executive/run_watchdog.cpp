#include "executive/run_watchdog.hpp"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <limits>
#include <string>

#include "executive/scenario_loader.hpp"

namespace pabt::executive {

namespace {

[[noreturn]] void refuse(const Scenario& s, const std::string& message) {
  throw ScenarioError({s.file, 0, 0}, message);
}

// As the loader's messages write numbers: "0.5", "240", "1e+300".
std::string format_number(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.12g", v);
  return buf;
}

bool positive_finite(double x) {
  return std::isfinite(x) && x > 0.0;
}

}  // namespace

double steps_per_tick(double tick_hz, double step_hz) {
  return std::round((1.0 / tick_hz) / (1.0 / step_hz));
}

void check_run_is_bounded(const Scenario& s, double max_sim_time) {
  const double tick_hz = s.limits.tick_hz;
  const double step_hz = s.world.physics.step_hz;
  if (!positive_finite(tick_hz)) {
    refuse(s, "limits.tick_hz is " + format_number(tick_hz) + ": a run needs a positive rate");
  }
  if (!positive_finite(step_hz)) {
    refuse(s, "physics.step_hz is " + format_number(step_hz) + ": a run needs a positive rate");
  }
  if (!positive_finite(max_sim_time)) {
    refuse(s, "the simulated-time limit is " + format_number(max_sim_time) +
                  ": a run needs a positive finite limit");
  }
  const std::string rates =
      "physics.step_hz " + format_number(step_hz) + " and limits.tick_hz " + format_number(tick_hz);
  const double per_tick = steps_per_tick(tick_hz, step_hz);
  if (!(per_tick >= 1.0)) {
    refuse(s, rates +
                  " make 0 physics steps per tick: simulated time would never advance (the "
                  "physics rate must be at least half the control rate)");
  }
  if (per_tick > kMaxStepsPerTick) {
    refuse(s, rates + " make " + format_number(per_tick) + " physics steps per tick; at most " +
                  format_number(kMaxStepsPerTick) + " are supported");
  }
  const double steps = std::ceil(max_sim_time * tick_hz) * per_tick;
  if (!(steps <= kMaxStepsPerRun)) {
    refuse(s, rates + " and the simulated-time limit " + format_number(max_sim_time) + " s make " +
                  format_number(steps) + " physics steps; at most " +
                  format_number(kMaxStepsPerRun) + " are supported in one run");
  }
}

RunWatchdog::RunWatchdog(const Scenario& scenario, WatchdogBudget budget, Clock clock)
    : scenario_(scenario),
      budget_(budget),
      clock_(clock ? std::move(clock) : Clock([] {
        return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch())
            .count();
      })),
      started_(clock_()),
      last_sim_time_(-std::numeric_limits<double>::infinity()) {}

void RunWatchdog::check(double sim_time) {
  if (!(sim_time > last_sim_time_)) {
    refuse(scenario_, "simulated time did not advance past " + format_number(sim_time) +
                          " s in a step of the world: the run would never end");
  }
  last_sim_time_ = sim_time;
  const double wall = clock_() - started_;
  const double budget = budget_.grace_seconds + budget_.per_sim_second * sim_time;
  if (wall > budget) {
    refuse(scenario_, "the run was stopped by its watchdog: " + format_number(wall) +
                          " s of wall time for " + format_number(sim_time) +
                          " s of simulated time, past its budget of " +
                          format_number(budget_.grace_seconds) + " s + " +
                          format_number(budget_.per_sim_second) + " s per simulated second");
  }
}

}  // namespace pabt::executive
