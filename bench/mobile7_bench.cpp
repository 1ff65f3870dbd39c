// pabt_mobile7, the 7-DOF mesh robot in the published layout (issue 22), in the scene of
// tests/scenarios/mobile7/mobile7_moving_obstacle.yaml (a room split by a partition with a
// door, a counter, a side table, a cleaning robot crossing the door), loaded from that file:
// the real-time factor with the robot driving and swinging its arm; one validity check of the
// whole robot (15 mesh links, convex hulls); a base route as the domain plans it
// (`ManipulationContext::plan_route`, the robot tucked); an IK solve as the domain asks for it
// (`ManipulationContext::solve_ik`, top-down over the counter).
//
//   build/bench/pabt_mobile7_bench --benchmark_repetitions=5
//   --benchmark_report_aggregates_only=true
//
// Targets (issue 22): ≥ 100× real time moving; ≤ 20 µs per validity check; base route median
// ≤ 20 ms; IK median ≤ 1 ms.

#include <benchmark/benchmark.h>

#include <cmath>
#include <filesystem>
#include <numbers>
#include <vector>

#include "executive/scenario_loader.hpp"
#include "planner/manipulation/manipulation_context.hpp"
#include "timed_calls.hpp"
#include "world/simulation.hpp"

namespace {

using namespace pabt::world;  // NOLINT: a benchmark program
using pabt::bench::run_timed;
using pabt::bench::skip_if_failed;
using pabt::bench::step_robot_moving;
using pabt::planner::manipulation::DomainParams;
using pabt::planner::manipulation::ManipulationContext;

SceneSpec bench_scene() {
  const auto file = std::filesystem::path(PABT_SOURCE_DIR) /
                    "tests/scenarios/mobile7/mobile7_moving_obstacle.yaml";
  SceneSpec s = pabt::executive::load_scenario(file).world;
  s.battery.capacity = s.battery.initial = 1e12;  // never runs out while benchmarking
  return s;
}

std::vector<double> tucked(const SceneSpec& s) {
  return s.robot.arm_start.at(0).second;
}

// One iteration is one 1/240 s step. The base drives to and fro in the first room while the
// arm pans from one side to the other, tucked: every step runs both controllers with their
// FCL blocking checks and poses the 15 link bodies.
void BM_Mobile7_Step_RobotMoving(benchmark::State& state) {
  const SceneSpec spec = bench_scene();
  Simulation sim(spec);
  sim.advance(1.0);
  std::vector<double> left = tucked(spec), right = tucked(spec);
  left[0] = 1.0;
  right[0] = -1.0;
  const auto last =
      step_robot_moving(state, sim, {{-2.2, -0.8, 0.5}, {-3.0, 0.6, -0.5}}, "arm", left, right);
  // Both: a pan of the 7-DOF arm can be stopped against the robot itself, not only the drive.
  skip_if_failed(state, sim, last.base);
  skip_if_failed(state, sim, last.arm);
}
BENCHMARK(BM_Mobile7_Step_RobotMoving)->Unit(benchmark::kMicrosecond)->UseRealTime();

// Base poses in front of the counter and arm configurations spread over the joint limits
// (a continuous joint over one turn): about half touch the counter or the robot itself.
std::vector<std::pair<Pose2, ArmJoints>> query_configs(const RobotModel& robot) {
  std::vector<std::pair<Pose2, ArmJoints>> out;
  for (int i = 0; i < 256; ++i) {
    const double u = std::sin(i * 12.9898) * 0.5 + 0.5, v = std::sin(i * 78.233) * 0.5 + 0.5;
    const Pose2 base{-1.9 + 0.8 * u, 1.5 + 0.3 * v, std::numbers::pi / 2 - 0.5 + u * v};
    std::vector<double> q(robot.arm(0).dof());
    for (std::size_t j = 0; j < q.size(); ++j) {
      const JointModel& jm = robot.arm(0).joints[j];
      const double lo = std::isfinite(jm.lower) ? jm.lower : -std::numbers::pi;
      const double hi = std::isfinite(jm.upper) ? jm.upper : std::numbers::pi;
      const double w = std::sin((i + 1) * (j + 3) * 4.1414) * 0.5 + 0.5;
      q[j] = lo + w * (hi - lo);
    }
    out.push_back({base, {q}});
  }
  return out;
}

// One check of the whole robot (base, wheels, torso, head, arm, palm, fingers) against the
// scene and itself.
void BM_Mobile7_RobotConfigFree(benchmark::State& state) {
  Simulation sim(bench_scene());
  sim.advance(0.5);
  const CollisionScene& scene = sim.collision_scene();
  const auto configs = query_configs(sim.robot());
  std::size_t i = 0, free = 0;
  for (auto _ : state) {
    const auto& [base, q] = configs[i++ % configs.size()];
    free += scene.robot_config_free(base, q);
  }
  state.counters["free_fraction"] = static_cast<double>(free) / static_cast<double>(i);
}
BENCHMARK(BM_Mobile7_RobotConfigFree)->Unit(benchmark::kMicrosecond);

// From the start to four goals in turn: in front of the counter, beside the tray through the
// door, the far corner through the door, the south-west corner. A new query seed each call.
void BM_Mobile7_BaseRoute(benchmark::State& state) {
  Simulation sim(bench_scene());
  ManipulationContext ctx(sim, DomainParams{});
  const std::vector<Pose2> goals{{-1.5, 1.62, std::numbers::pi / 2},
                                 {2.2, -1.62, -std::numbers::pi / 2},
                                 {3.3, 2.4, 0.0},
                                 {-3.3, -2.4, std::numbers::pi}};
  run_timed(state, [&](std::size_t i) {
    return ctx.routes().plan_route(goals[i % goals.size()], IgnoreSet{}).has_value();
  });
}
BENCHMARK(BM_Mobile7_BaseRoute)->Unit(benchmark::kMillisecond)->Iterations(40);

// Top-down targets spread over the counter's front strip, from a base pose in front of it,
// warm-started from the tucked arm (what a grasp query does first).
void BM_Mobile7_IkTopDown(benchmark::State& state) {
  const SceneSpec spec = bench_scene();
  Simulation sim(spec);
  ManipulationContext ctx(sim, DomainParams{});
  const Pose2 base{-1.5, 1.62, std::numbers::pi / 2};
  const std::vector<double> seed = tucked(spec);
  run_timed(state, [&](std::size_t i) {
    const double u = std::sin(static_cast<double>(i) * 12.9898) * 0.5 + 0.5;
    const double v = std::sin(static_cast<double>(i) * 78.233) * 0.5 + 0.5;
    const Eigen::Vector3d target(-1.8 + 0.6 * u, 2.15 + 0.15 * v, 0.745);
    return ctx.reach().solve_ik(0, base, target, Eigen::Vector3d(0, 0, -1), seed).has_value();
  });
}
BENCHMARK(BM_Mobile7_IkTopDown)->Unit(benchmark::kMillisecond)->Iterations(400);

}  // namespace

BENCHMARK_MAIN();
