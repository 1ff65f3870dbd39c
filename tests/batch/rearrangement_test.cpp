#include "executive/generate/rearrangement_scenario.hpp"

#include <gtest/gtest.h>

#include <unistd.h>
#include <filesystem>
#include <fstream>
#include <map>

#include "executive/executive.hpp"
#include "executive/scenario_loader.hpp"
#include "planner/manipulation/manipulation_domain.hpp"

namespace pabt::generate {
namespace {

namespace fs = std::filesystem;

const std::string kUrdf = std::string(PABT_SOURCE_DIR) + "/scenarios/robots/single_arm.urdf";

// Loads the generated text as `pabt` does: goals checked against the domain's predicates. The
// file's name tells every option apart: CTest runs the test cases in parallel processes.
executive::Scenario load(const RearrangementOptions& o) {
  const fs::path file = fs::temp_directory_path() /
                        ("pabt_rearrangement_" + std::to_string(o.objects) + "_" +
                         std::to_string(o.seed) + (o.mover ? "" : "_still") +
                         (o.row_length > 0 ? "_rows" + std::to_string(o.row_length) : "") + "_" +
                         std::to_string(::getpid()) + ".yaml");
  std::ofstream(file) << rearrangement_yaml(o);
  executive::LoadOptions options;
  for (const auto& p : planner::manipulation::manipulation_vocabulary())
    options.predicates.push_back({p.name, p.param_types});
  return executive::load_scenario(file, options);
}

TEST(Rearrangement, EverySizeOfTheStudyLoads) {
  for (const int n : {1, 2, 5, 10, 20, 50}) {
    for (const bool mover : {true, false}) {
      const executive::Scenario s = load({n, 3, mover, kUrdf});
      EXPECT_EQ(s.world.objects.size(), static_cast<std::size_t>(n));
      EXPECT_EQ(s.goals.size(), static_cast<std::size_t>(n));
      EXPECT_EQ(s.world.movers.size(), mover ? 1u : 0u);
      EXPECT_EQ(s.seed, 3u);
      // Limits grow with N.
      EXPECT_GE(s.limits.max_expansions, 10u * static_cast<std::size_t>(n));
      EXPECT_GE(s.limits.max_sim_time, 60.0 * n);
    }
  }
  EXPECT_THROW(rearrangement_yaml({0, 1, true, kUrdf}), std::invalid_argument);
}

// With a fixed row length only the number of rows grows: every cube stands within the same
// five columns, every bin receives at most five cubes, and the room is as wide at N = 50 as
// at N = 10, so the drive from a cube to its bin does not grow with N.
TEST(Rearrangement, AFixedRowLengthKeepsEveryRowAsLongAtEveryN) {
  RearrangementOptions ten{10, 1, true, kUrdf, 5};
  RearrangementOptions fifty{50, 1, true, kUrdf, 5};
  const executive::Scenario a = load(ten);
  const executive::Scenario b = load(fifty);
  EXPECT_EQ(a.world.regions.size(), 2u);
  EXPECT_EQ(b.world.regions.size(), 10u);
  EXPECT_EQ(a.world.physics.floor_min.x(), b.world.physics.floor_min.x());
  EXPECT_EQ(a.world.physics.floor_max.x(), b.world.physics.floor_max.x());
  EXPECT_GT(b.world.physics.floor_max.y(), a.world.physics.floor_max.y());
  std::map<std::string, int> cubes_per_bin;
  for (const auto& goal : b.goals)
    ++cubes_per_bin[goal.literal.args.at(1)];
  EXPECT_EQ(cubes_per_bin.size(), 10u);
  for (const auto& [bin, count] : cubes_per_bin)
    EXPECT_EQ(count, 5) << bin;
  // The default square grid widens instead: 8 columns at N = 50.
  const executive::Scenario grid = load({50, 1, true, kUrdf});
  EXPECT_GT(grid.world.physics.floor_max.x(), b.world.physics.floor_max.x());
  EXPECT_EQ(grid.world.regions.size(), 7u);
  EXPECT_THROW(rearrangement_yaml({5, 1, true, kUrdf, -1}), std::invalid_argument);
}

TEST(Rearrangement, StartPositionsComeFromTheSeed) {
  const auto a = load({5, 1, true, kUrdf}).world.objects;
  const auto b = load({5, 2, true, kUrdf}).world.objects;
  const auto a_again = load({5, 1, true, kUrdf}).world.objects;
  ASSERT_EQ(a.size(), 5u);
  EXPECT_NE(a[0].position, b[0].position);
  EXPECT_EQ(a[0].position, a_again[0].position);
}

// The small ones reach the goal (and so does a mover-free one): the generated rooms are
// solvable.
TEST(Rearrangement, SmallRoomsReachTheGoal) {
  for (const RearrangementOptions& o :
       {RearrangementOptions{1, 1, true, kUrdf}, RearrangementOptions{2, 1, true, kUrdf},
        RearrangementOptions{2, 2, false, kUrdf}}) {
    const executive::Scenario s = load(o);
    executive::Executive exec(s);
    const executive::RunReport r = exec.run();
    EXPECT_EQ(r.outcome, executive::Outcome::GoalReached)
        << o.objects << " objects, seed " << o.seed << ": " << executive::to_string(r.outcome)
        << " " << r.unachievable_reason;
  }
}

}  // namespace
}  // namespace pabt::generate
