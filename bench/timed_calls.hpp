#pragma once

// Per-call timing for benchmarks whose calls differ (a new seed or a new target each call):
// the median and 95th percentile of the calls' wall and CPU times, which Google Benchmark's
// mean hides. Shared by the motion and the robot benchmarks. And the simulation benchmarks'
// real-time factor with the robot moving (the world and the mobile7 benchmarks).

#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <ctime>
#include <string_view>
#include <vector>

#include "world/simulation.hpp"

namespace pabt::bench {

/// This thread's CPU time in microseconds: unlike wall time, not inflated when the (shared,
/// 2-core) machine preempts the benchmark.
inline double thread_cpu_us() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) * 1e6 + static_cast<double>(t.tv_nsec) * 1e-3;
}

/// The value below which a fraction `f` of `v` lies (nearest rank; sorts `v`).
inline double percentile(std::vector<double>& v, double f) {
  std::sort(v.begin(), v.end());
  return v[static_cast<std::size_t>(f * static_cast<double>(v.size() - 1))];
}

/// Times each call of `body(i)` (i counts calls; it returns whether the call succeeded) and
/// reports the median and 95th percentile of the wall and CPU times of the calls, in
/// microseconds, and the share of calls that succeeded.
template <class Body>
void run_timed(benchmark::State& state, Body body) {
  std::vector<double> wall, cpu;
  std::size_t succeeded = 0;
  for (auto _ : state) {
    // The CPU clock is a system call (about a microsecond): read it outside the wall window.
    const double c0 = thread_cpu_us();
    const auto t0 = std::chrono::steady_clock::now();
    succeeded += body(wall.size());
    const auto t1 = std::chrono::steady_clock::now();
    cpu.push_back(thread_cpu_us() - c0);
    wall.push_back(std::chrono::duration<double, std::micro>(t1 - t0).count());
  }
  const double calls = static_cast<double>(wall.size());
  state.counters["p50_us"] = percentile(wall, 0.50);
  state.counters["p95_us"] = percentile(wall, 0.95);
  state.counters["cpu_p50_us"] = percentile(cpu, 0.50);
  state.counters["cpu_p95_us"] = percentile(cpu, 0.95);
  state.counters["success"] = static_cast<double>(succeeded) / calls;
}

/// The real-time factor as the counter "rtf": simulated seconds per wall second, one
/// iteration being one step of `sim`.
inline void set_rtf(benchmark::State& state, const world::Simulation& sim) {
  state.counters["rtf"] = benchmark::Counter(
      static_cast<double>(state.iterations()) * sim.step_size(), benchmark::Counter::kIsRate);
}

/// The commands a moving-robot benchmark gave last.
struct MovingCommands {
  world::CommandId base = world::kNoCommand;
  world::CommandId arm = world::kNoCommand;
};

/// One step per iteration with the robot moving the whole time: the base drives the `legs` in
/// turn, arm `arm` swings from `left` to `right` and back, each given again as soon as it ends,
/// so every step runs both controllers with their FCL blocking checks and poses the link
/// bodies. Sets "rtf"; returns the last commands, for the caller's own checks of how they
/// ended.
inline MovingCommands step_robot_moving(benchmark::State& state, world::Simulation& sim,
                                        const std::vector<world::Pose2>& legs, std::string_view arm,
                                        const std::vector<double>& left,
                                        const std::vector<double>& right) {
  MovingCommands c;
  std::size_t leg = 0;
  for (auto _ : state) {
    if (c.base == world::kNoCommand || !sim.command_status(c.base).running())
      c.base = sim.follow_base_path({legs[leg++ % legs.size()]});
    if (c.arm == world::kNoCommand || !sim.command_status(c.arm).running())
      c.arm = sim.follow_arm_path(arm, {left, right});
    sim.step();
  }
  set_rtf(state, sim);
  return c;
}

/// Marks the benchmark failed when command `id` ended failed.
inline void skip_if_failed(benchmark::State& state, world::Simulation& sim, world::CommandId id) {
  if (!sim.command_status(id).running() && sim.command_status(id).failed())
    state.SkipWithError(sim.command_status(id).message.c_str());
}

}  // namespace pabt::bench
