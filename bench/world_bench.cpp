// World speed: the real-time factor of a headless scene (the single-arm robot, 10 objects, 2
// movers) with the robot idle and with the robot driving and moving its arm; the FCL scene's
// refresh; the planner's validity queries; forward kinematics.
//
//   build/bench/pabt_world_bench --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
//
// `rtf` is simulated seconds per wall-clock second (the real-time factor); the step benchmarks
// use wall-clock time.

#include <benchmark/benchmark.h>

#include <cmath>
#include <filesystem>
#include <string>
#include <vector>

#include "timed_calls.hpp"
#include "world/geometry.hpp"
#include "world/robot_model.hpp"
#include "world/self_collision_matrix.hpp"
#include "world/simulation.hpp"

namespace {

using namespace pabt::world;
using pabt::bench::set_rtf;
using pabt::bench::skip_if_failed;
using pabt::bench::step_robot_moving;

const std::vector<double> kFolded{0.0, -1.2, 2.4, 0.3};

ObjectSpec object(std::string name, Shape shape, Eigen::Vector3d at) {
  ObjectSpec o;
  o.name = std::move(name);
  o.shape = shape;
  o.position = at;
  return o;
}

// A room with a table; four objects on the table, six on the floor; a cart going back and forth
// through the floor objects and a ball-shaped robot circling the room. `meshes`: the robot is
// mesh_arm (single_arm with its link shapes as STL and COLLADA meshes, collided as hulls).
SceneSpec bench_scene(bool meshes = false) {
  SceneSpec s;
  const std::filesystem::path robots = std::filesystem::path(PABT_SOURCE_DIR) / "scenarios/robots";
  s.robot.urdf = robots / (meshes ? "mesh_arm.urdf" : "single_arm.urdf");
  if (meshes) s.robot.packages = {{"pabt_mesh_arm", robots / "pabt_mesh_arm"}};
  s.robot.arm_start = {{"arm", kFolded}};
  s.battery.capacity = s.battery.initial = 1e12;  // never runs out while benchmarking
  FurnitureSpec table;
  table.name = "table";
  table.size = {1.0, 0.8, 0.6};
  table.position = {2.0, 0.0, 0.3};
  FurnitureSpec shelf;
  shelf.name = "shelf";
  shelf.size = {0.4, 1.5, 1.2};
  shelf.position = {-2.5, 2.0, 0.6};
  s.furniture = {table, shelf};
  for (int i = 0; i < 4; ++i)
    s.objects.push_back(object("table_" + std::to_string(i), Shape::box(0.05, 0.05, 0.05),
                               {1.7 + 0.2 * i, -0.2 + 0.13 * i, 0.625}));
  for (int i = 0; i < 6; ++i) {
    const Shape shape = i % 3 == 0   ? Shape::sphere(0.04)
                        : i % 3 == 1 ? Shape::cylinder(0.03, 0.1)
                                     : Shape::box(0.06, 0.06, 0.06);
    s.objects.push_back(
        object("floor_" + std::to_string(i), shape, {-1.5 + 0.6 * i, -1.5, shape.height() / 2}));
  }
  MoverSpec cart;
  cart.name = "cart";
  cart.shape = Shape::box(0.4, 0.4, 0.5);
  cart.waypoints = {{-2.0, -1.5, 0.25}, {2.5, -1.5, 0.25}};
  cart.mode = MoverMode::BackAndForth;
  cart.speed = 0.4;
  MoverSpec rover;
  rover.name = "rover";
  rover.shape = Shape::sphere(0.2);
  rover.waypoints = {{-3, -3, 0.2}, {3, -3, 0.2}, {3, 3, 0.2}, {-3, 3, 0.2}};
  rover.mode = MoverMode::Loop;
  rover.speed = 0.6;
  s.movers = {cart, rover};
  return s;
}

// One iteration is one 1/240 s step.
void BM_Step_RobotIdle(benchmark::State& state) {
  Simulation sim(bench_scene());
  sim.advance(2.0);  // let the objects settle first
  for (auto _ : state)
    sim.step();
  set_rtf(state, sim);
}
BENCHMARK(BM_Step_RobotIdle)->Unit(benchmark::kMicrosecond)->UseRealTime();

// The robot drives back and forth and swings its arm the whole time: every step runs the base
// and arm controllers with their FCL blocking checks and poses the link bodies.
void BM_Step_RobotMoving(benchmark::State& state) {
  Simulation sim(bench_scene(state.range(0) != 0));
  sim.advance(2.0);
  std::vector<double> left = kFolded, right = kFolded;
  left[0] = 1.0;
  right[0] = -1.0;
  const auto last =
      step_robot_moving(state, sim, {{0.8, 0.5, 0.5}, {-0.8, 0.8, -0.5}}, "arm", left, right);
  skip_if_failed(state, sim, last.base);
}
// Arg 0: primitive link shapes; 1: the same links as meshes.
BENCHMARK(BM_Step_RobotMoving)->Arg(0)->Arg(1)->Unit(benchmark::kMicrosecond)->UseRealTime();

// Bringing the FCL scene up to date after a step (objects, movers, robot); the step itself is
// not timed.
void BM_CollisionSceneRefresh(benchmark::State& state) {
  Simulation sim(bench_scene());
  sim.advance(0.5);  // objects still moving, movers always
  for (auto _ : state) {
    state.PauseTiming();
    sim.step();
    state.ResumeTiming();
    benchmark::DoNotOptimize(&sim.collision_scene());
  }
}
BENCHMARK(BM_CollisionSceneRefresh)->Unit(benchmark::kMicrosecond);

// Configurations around the table, about half of them in collision (table, self, floor).
std::vector<std::pair<Pose2, ArmJoints>> query_configs(const RobotModel& robot) {
  std::vector<std::pair<Pose2, ArmJoints>> out;
  for (int i = 0; i < 256; ++i) {
    const double u = std::sin(i * 12.9898) * 0.5 + 0.5, v = std::sin(i * 78.233) * 0.5 + 0.5;
    const Pose2 base{1.0 + 0.4 * u, -0.3 + 0.6 * v, -0.5 + u * v};
    std::vector<double> q(robot.arm(0).dof());
    for (std::size_t j = 0; j < q.size(); ++j) {
      const JointModel& jm = robot.arm(0).joints[j];
      const double w = std::sin((i + 1) * (j + 3) * 4.1414) * 0.5 + 0.5;
      q[j] = jm.lower + w * (jm.upper - jm.lower);
    }
    out.push_back({base, {q}});
  }
  return out;
}

void BM_RobotConfigFree(benchmark::State& state) {
  Simulation sim(bench_scene(state.range(0) != 0));
  sim.advance(1.0);
  const CollisionScene& scene = sim.collision_scene();
  const auto configs = query_configs(sim.robot());
  std::size_t i = 0, free = 0;
  for (auto _ : state) {
    const auto& [base, q] = configs[i++ % configs.size()];
    free += scene.robot_config_free(base, q);
  }
  state.counters["free_fraction"] = static_cast<double>(free) / static_cast<double>(i);
}
// Arg 0: primitive link shapes; 1: the same links as meshes (convex hulls in FCL).
BENCHMARK(BM_RobotConfigFree)->Arg(0)->Arg(1)->Unit(benchmark::kMicrosecond);

void BM_BasePoseFree(benchmark::State& state) {
  Simulation sim(bench_scene());
  sim.advance(1.0);
  const CollisionScene& scene = sim.collision_scene();
  const auto configs = query_configs(sim.robot());
  std::size_t i = 0;
  for (auto _ : state)
    benchmark::DoNotOptimize(scene.base_pose_free(configs[i++ % configs.size()].first));
}
BENCHMARK(BM_BasePoseFree)->Unit(benchmark::kMicrosecond);

// A 3 m base path swept at the default 2 cm resolution (about 150 robot placements).
void BM_SweptBasePath3m(benchmark::State& state) {
  Simulation sim(bench_scene());
  sim.advance(1.0);
  const CollisionScene& scene = sim.collision_scene();
  const std::vector<Pose2> path{{0, 0, 0}, {1.0, 1.0, 0.8}, {-1.0, 1.5, 2.0}};
  const IgnoreSet movable_only = IgnoreSet().add(BodyCategory::Furniture);
  for (auto _ : state)
    benchmark::DoNotOptimize(scene.first_base_path_blocker(path, movable_only));
}
BENCHMARK(BM_SweptBasePath3m)->Unit(benchmark::kMicrosecond);

void BM_TcpPose(benchmark::State& state) {
  const RobotModel robot =
      RobotModel::load(std::filesystem::path(PABT_SOURCE_DIR) / "scenarios/robots/single_arm.urdf");
  std::vector<double> q{0.3, -0.2, 0.9, 0.4};
  for (auto _ : state) {
    q[0] += 1e-9;
    benchmark::DoNotOptimize(robot.tcp_pose(0, q, {0.5, 0.2, 0.1}));
  }
}
BENCHMARK(BM_TcpPose);

void BM_ArmFk(benchmark::State& state) {
  const RobotModel robot =
      RobotModel::load(std::filesystem::path(PABT_SOURCE_DIR) / "scenarios/robots/single_arm.urdf");
  std::vector<double> q{0.3, -0.2, 0.9, 0.4};
  ArmFk out;
  for (auto _ : state) {
    q[0] += 1e-9;
    robot.fk(0, q, {0.5, 0.2, 0.1}, out);
    benchmark::DoNotOptimize(out.tcp);
  }
}
BENCHMARK(BM_ArmFk);

// The self-collision matrix of a shipped robot computed from scratch (no cache): the cost of
// a robot's first load on a machine (docs/world.md, *Self-collision*). Counters: the pairs of
// links with geometry under each rule.
void BM_SelfCollisionMatrix(benchmark::State& state) {
  const char* files[] = {"single_arm.urdf", "dual_arm.urdf", "mesh_arm.urdf"};
  const std::filesystem::path robots = std::filesystem::path(PABT_SOURCE_DIR) / "scenarios/robots";
  const RobotModel robot = RobotModel::load(robots / files[state.range(0)],
                                            {{"pabt_mesh_arm", robots / "pabt_mesh_arm"}});
  state.SetLabel(files[state.range(0)]);
  SelfCollisionMatrix m;
  for (auto _ : state)
    benchmark::DoNotOptimize(m = SelfCollisionMatrix::compute(robot));
  for (const PairRule r : {PairRule::Checked, PairRule::Adjacent, PairRule::Rigid,
                           PairRule::Default, PairRule::Always, PairRule::Never})
    state.counters[std::string(to_string(r))] = 0;
  for (std::size_t a = 0; a < robot.links().size(); ++a)
    for (std::size_t b = a + 1; b < robot.links().size(); ++b)
      if (!robot.link(a).collisions.empty() && !robot.link(b).collisions.empty())
        state.counters[std::string(to_string(m.rule(a, b)))] += 1;
}
BENCHMARK(BM_SelfCollisionMatrix)->DenseRange(0, 2)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
