// Random ranges: drawn from the seed, reproducibly, in file order, by the documented mapping.

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <set>

#include "executive/random_ranges.hpp"
#include "executive/scenario_loader.hpp"
#include "scenario_test_support.hpp"

namespace pabt::executive {
namespace {

using testing::data_path;
using testing::TempDir;
using testing::test_options;

Scenario load_with_seed(const std::filesystem::path& file, std::uint64_t seed) {
  LoadOptions options = test_options();
  options.seed = seed;
  return load_scenario(file, options);
}

// The values random.yaml draws, in the order its ranges are written.
struct Drawn {
  double start_x, cube_x, mass;
  float color_r;
  int on_attempt;
  std::string goal;
  friend bool operator==(const Drawn&, const Drawn&) = default;
};

Drawn drawn(const Scenario& s) {
  const world::ObjectSpec& cube = s.world.objects.at(0);
  return {s.world.robot.start.x,
          cube.position.x(),
          cube.mass,
          cube.color.r,
          s.world.faults.at(0).on_attempt.value(),
          s.goals.at(0).literal.to_string()};
}

TEST(RandomRanges, TheStandardFixesTheEngine) {
  // [rand.predef]: the 10000th output of a default-constructed mt19937_64. The loader's
  // reproducibility rests on it.
  std::mt19937_64 engine;
  engine.discard(9999);
  EXPECT_EQ(engine(), 9981545732273789042ull);
}

TEST(RandomRanges, MappingToNumbers) {
  EXPECT_EQ(draw_real(2.0, 4.0, 0.0), 2.0);
  EXPECT_EQ(draw_real(2.0, 4.0, 0.5), 3.0);
  EXPECT_EQ(draw_real(1.5, 1.5, 0.7), 1.5);
  EXPECT_EQ(draw_integer(1, 3, 0.0), 1);
  EXPECT_EQ(draw_integer(1, 3, 0.34), 2);
  EXPECT_EQ(draw_integer(1, 3, std::nextafter(1.0, 0.0)), 3);
  EXPECT_EQ(draw_integer(-5, -5, 0.9), -5);
  EXPECT_EQ(draw_index(3, 0.0), 0u);
  EXPECT_EQ(draw_index(3, std::nextafter(1.0, 0.0)), 2u);
  std::mt19937_64 engine(3);
  for (int i = 0; i < 1000; ++i) {
    const double u = unit_draw(engine);
    ASSERT_GE(u, 0.0);
    ASSERT_LT(u, 1.0);
  }
}

TEST(RandomRanges, DrawsAreTheDocumentedOnesInFileOrder) {
  // docs/scenario-format.md: the i-th range written in the file takes the i-th output x of
  // std::mt19937_64(seed), u = (x >> 11) / 2^53, and maps it to lo + u (hi - lo),
  // lo + floor(u (hi - lo + 1)) for integers, or option floor(u n).
  std::mt19937_64 engine(7);
  std::vector<double> u;
  for (int i = 0; i < 6; ++i)
    u.push_back(static_cast<double>(engine() >> 11) / 9007199254740992.0);
  const Drawn d = drawn(load_scenario(data_path("good/random.yaml"), test_options()));
  EXPECT_DOUBLE_EQ(d.start_x, -1.0 + u[0] * 2.0);
  EXPECT_DOUBLE_EQ(d.cube_x, 1.5 + u[1] * 1.0);
  EXPECT_DOUBLE_EQ(d.mass, 0.1 + u[2] * 0.4);
  const float reds[] = {0.9f, 0.1f, 0.1f};  // red, green, blue
  EXPECT_EQ(d.color_r, reds[static_cast<int>(std::floor(u[3] * 3))]);
  EXPECT_EQ(d.on_attempt, 1 + static_cast<int>(std::floor(u[4] * 3)));
  EXPECT_EQ(d.goal, std::floor(u[5] * 2) == 0 ? "in_region(cube, left_zone)"
                                              : "in_region(cube, right_zone)");
}

TEST(RandomRanges, SameFileAndSeedGiveTheSameScenario) {
  const auto file = data_path("good/random.yaml");
  EXPECT_EQ(drawn(load_scenario(file, test_options())), drawn(load_scenario(file, test_options())));
  EXPECT_EQ(drawn(load_with_seed(file, 1234)), drawn(load_with_seed(file, 1234)));
  // The file says seed 7; the option replaces it.
  EXPECT_EQ(drawn(load_with_seed(file, 7)), drawn(load_scenario(file, test_options())));
}

// `pabt run --without-disturbances`: the twin leaves out the events and faults of the scenario
// the seed drew, and nothing else.
TEST(RandomRanges, AnUndisturbedTwinKeepsEveryOtherDraw) {
  const auto file = data_path("good/random.yaml");
  for (std::uint64_t seed = 1; seed <= 5; ++seed) {
    const Scenario s = load_with_seed(file, seed);
    ASSERT_FALSE(s.world.faults.empty());
    Scenario twin = s;
    remove_disturbances(twin);
    EXPECT_TRUE(twin.world.faults.empty());
    EXPECT_TRUE(twin.world.events.empty());
    const world::ObjectSpec& cube = twin.world.objects.at(0);
    EXPECT_EQ(twin.world.robot.start.x, s.world.robot.start.x);
    EXPECT_EQ(cube.position, s.world.objects.at(0).position);
    EXPECT_EQ(cube.mass, s.world.objects.at(0).mass);
    EXPECT_EQ(twin.goals.at(0).literal.to_string(), s.goals.at(0).literal.to_string());
    EXPECT_EQ(twin.world.seed, s.world.seed);
  }
}

TEST(RandomRanges, DifferentSeedsGiveDifferentScenarios) {
  const auto file = data_path("good/random.yaml");
  std::set<double> masses, xs;
  std::set<int> attempts;
  std::set<std::string> goals;
  std::set<float> colors;
  for (std::uint64_t seed = 1; seed <= 30; ++seed) {
    const Scenario s = load_with_seed(file, seed);
    const Drawn d = drawn(s);
    EXPECT_EQ(s.world.seed, seed);
    EXPECT_GE(d.mass, 0.1);
    EXPECT_LE(d.mass, 0.5);
    EXPECT_GE(d.on_attempt, 1);
    EXPECT_LE(d.on_attempt, 3);
    masses.insert(d.mass);
    xs.insert(d.start_x);
    attempts.insert(d.on_attempt);
    goals.insert(d.goal);
    colors.insert(d.color_r);
  }
  EXPECT_EQ(masses.size(), 30u);
  EXPECT_EQ(xs.size(), 30u);
  EXPECT_EQ(attempts.size(), 3u);
  EXPECT_EQ(goals.size(), 2u);
  EXPECT_GE(colors.size(), 2u);
}

TEST(RandomRanges, FileOrderNotTheOrderSectionsAreRead) {
  // The loader reads objects before movers; here the mover's range is written first, so it
  // takes the first draw.
  TempDir dir("file_order");
  dir.write("robots/tiny.urdf", testing::read_text(data_path("robots/tiny.urdf")));
  const auto file = dir.write("s/order.yaml",
                              "robot: {urdf: ../robots/tiny.urdf}\n"
                              "goals: [battery_ok]\n"
                              "movers:\n"
                              "  - name: cat\n"
                              "    waypoints: [[0, 0, 0.15], [1, 0, 0.15]]\n"
                              "    speed: {uniform: [1, 2]}\n"
                              "objects:\n"
                              "  - name: cube\n"
                              "    mass: {uniform: [1, 2]}\n");
  std::mt19937_64 engine(5);
  const double first = 1.0 + static_cast<double>(engine() >> 11) / 9007199254740992.0;
  const double second = 1.0 + static_cast<double>(engine() >> 11) / 9007199254740992.0;
  const Scenario s = load_with_seed(file, 5);
  EXPECT_DOUBLE_EQ(s.world.movers.at(0).speed, first);
  EXPECT_DOUBLE_EQ(s.world.objects.at(0).mass, second);
}

TEST(RandomRanges, EveryOptionIsCheckedWhateverTheSeed) {
  // `mass: {choice: [0.1, heavy]}`: wrong for every seed, not only those that draw "heavy";
  // likewise a range that reaches out of bounds and a choice of names with an unknown one.
  for (std::uint64_t seed = 1; seed <= 10; ++seed) {
    EXPECT_THROW(load_with_seed(data_path("bad/random_choice_bad_option.yaml"), seed),
                 ScenarioError)
        << "seed " << seed;
    EXPECT_THROW(load_with_seed(data_path("bad/random_uniform_out_of_bound.yaml"), seed),
                 ScenarioError)
        << "seed " << seed;
    EXPECT_THROW(load_with_seed(data_path("bad/random_choice_unknown_name.yaml"), seed),
                 ScenarioError)
        << "seed " << seed;
  }
}

}  // namespace
}  // namespace pabt::executive
