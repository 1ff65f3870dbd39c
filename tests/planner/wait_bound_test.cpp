// Waits are bounded per mover, not per wait node (planner/manipulation/wait_ledger.hpp), and a
// mover standing over a place is waited for, not taken for a wall
// (planner/manipulation/mover_checks.hpp). The scenes: tests/scenarios/robust/parked_cart.yaml
// and dock_cart.yaml.

#include <memory>
#include <string>
#include <vector>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "bt/tree.hpp"
#include "domain_achievers.hpp"
#include "planner/manipulation/base_actions.hpp"
#include "planner/manipulation/manipulation_domain.hpp"
#include "planner/manipulation/mover_checks.hpp"
#include "planner/manipulation/wait_ledger.hpp"
#include "world/simulation.hpp"

namespace pabt::planner::manipulation {
namespace {

using ::testing::HasSubstr;

TEST(WaitLedger, SumsTheWaitsForOneMoverUntilItIsSeenOutOfTheWay) {
  WaitLedger waits(8.0);
  waits.charge("cart", 5.0);
  waits.charge("roomba", 7.0);
  waits.charge("cart", 3.5);  // a second wait node, the same cart
  EXPECT_DOUBLE_EQ(waits.waited("cart"), 8.5);
  EXPECT_TRUE(waits.spent("cart"));
  EXPECT_FALSE(waits.spent("roomba")) << "per mover";
  waits.cleared("cart");
  EXPECT_DOUBLE_EQ(waits.waited("cart"), 0.0) << "it moved on: the next wait starts afresh";
  EXPECT_FALSE(waits.spent("cart"));
  waits.charge("cart", -1.0);
  EXPECT_DOUBLE_EQ(waits.waited("cart"), 0.0) << "no negative waits";
}

// The robot holds the cube; the zone is 2.3 m ahead. A tall cart drives in from the north and
// parks over the zone at about 3 s, for good.
world::SceneSpec cart_parks_over_the_zone() {
  world::SceneSpec s;
  s.base_dir = std::string(PABT_SOURCE_DIR) + "/scenarios";
  s.robot.urdf = "robots/single_arm.urdf";
  s.robot.arm_start = {{"arm", {0.0, -1.2, 2.4, 0.3}}};
  s.robot.initially_held = std::make_pair(std::string("arm"), std::string("cube"));
  world::ObjectSpec cube;
  cube.name = "cube";
  cube.shape = world::Shape::box(0.05, 0.05, 0.05);
  cube.position = {0.3, 0.0, 0.5};
  s.objects = {cube};
  s.regions = {{"zone", {2.15, -0.15, 0.0}, {2.45, 0.15, 0.3}}};
  world::MoverSpec cart;
  cart.name = "cart";
  cart.shape = world::Shape::box(0.6, 0.6, 0.6);
  cart.waypoints = {{2.3, 3.0, 0.3}, {2.3, 0.0, 0.3}};
  cart.speed = 1.0;
  s.movers = {cart};
  return s;
}

struct CartOverTheZone : ::testing::Test {
  world::SceneSpec spec = cart_parks_over_the_zone();
  world::Simulation sim{spec};
  DomainParams params = [] {
    DomainParams p;
    p.wait_timeout = 2.0;
    return p;
  }();
  ManipulationContext ctx{sim, params};
  Domain domain = make_manipulation_domain(ctx);
  std::vector<ActionInstance> achievers(const char* text, std::string* why = nullptr) {
    return testing::achievers_of(domain, text, why);
  }
  // Binds the placement zone#1 before the cart comes, and lets the cart park.
  void cart_parks() {
    ASSERT_EQ(achievers("in_region(cube, zone)").size(), 1u);
    sim.advance(4.0);
    ASSERT_LT((sim.mover_position("cart") - Eigen::Vector3d(2.3, 0.0, 0.3)).norm(), 1e-6);
  }
};

TEST_F(CartOverTheZone, AMoverOverThePlaceIsNamed) {
  cart_parks();
  EXPECT_EQ(mover_over(sim, {2.3, 0.0, 0.025}).value_or(""), "cart");
  EXPECT_FALSE(mover_over(sim, {2.3, 1.2, 0.025}).has_value()) << "beside it";
}

// Before, the reach tests of base-pose sampling counted the cart as a wall: "no free base
// pose from which 'arm' reaches 'zone#1'", and the goal was unachievable while the cart would
// leave. Now the pose is sampled as if the cart had left, and the cart blocks path_clear.
TEST_F(CartOverTheZone, APlaceUnderAParkedMoverIsReachableLaterAndItsWayIsNotClear) {
  cart_parks();
  std::string why;
  ASSERT_EQ(achievers("reachable(arm, zone#1)", &why).size(), 1u) << why;
  const auto blocker = ctx.routes().route_blocker("zone#1");
  ASSERT_TRUE(blocker.has_value());
  EXPECT_EQ(blocker->body, "cart");
  EXPECT_EQ(blocker->category, world::BodyCategory::Mover);
  const auto wait = achievers("path_clear(zone#1)");
  ASSERT_EQ(wait.size(), 1u);
  EXPECT_EQ(wait[0].name, "WaitUntilClear(zone#1)");
}

// The bound is per mover: once the robot has waited wait_timeout for the cart, no wait for it
// runs again, whichever node or route it comes from (the stale-subtree refresh drew new
// placements behind the same cart, each with a fresh wait of its own: 133 s in parked_cart).
TEST_F(CartOverTheZone, OnceTheWaitForAMoverIsSpentNoWaitForItRunsAgain) {
  cart_parks();
  ASSERT_EQ(achievers("reachable(arm, zone#1)").size(), 1u);
  auto wait = achievers("path_clear(zone#1)");
  ASSERT_EQ(wait.size(), 1u);
  bt::Tree tree{[this] { return sim.time(); }};
  bt::Action& first = tree.adopt(wait[0].make_action(), wait[0].name);
  tree.set_root(first);
  const double started = sim.time();
  bt::Status s = bt::Status::Running;
  while (s == bt::Status::Running && sim.time() < started + 10.0) {
    s = tree.tick();
    sim.advance(0.1);
  }
  ASSERT_EQ(s, bt::Status::Failure);
  EXPECT_NEAR(sim.time() - started, params.wait_timeout, 0.25);
  const auto& planned = dynamic_cast<const PlannedAction&>(first);
  EXPECT_TRUE(planned.gave_up());
  EXPECT_THAT(planned.failure_reason(), HasSubstr("still blocked by 'cart'"));
  EXPECT_THAT(planned.failure_reason(), HasSubstr("limits.wait_timeout"));

  std::string why;
  EXPECT_TRUE(achievers("path_clear(zone#1)", &why).empty()) << "no new wait node for the cart";
  EXPECT_THAT(why, HasSubstr("the mover 'cart'"));
  EXPECT_THAT(why, HasSubstr("limits.wait_timeout"));

  // A wait node made before the bound was spent (another route behind the same cart) gives up
  // at once too.
  bt::Tree other{[this] { return sim.time(); }};
  other.set_root(other.adopt(wait[0].make_action(), wait[0].name));
  other.tick();
  EXPECT_EQ(other.tick(), bt::Status::Failure) << "within the same instant, without waiting";
}

}  // namespace
}  // namespace pabt::planner::manipulation
