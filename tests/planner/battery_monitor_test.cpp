// `battery_ok` keeps its hysteresis in the domain's monitor, not in each closure: a condition
// bound after the battery dropped agrees with one bound before, while the level climbs back
// between the low threshold and full.

#include <gtest/gtest.h>

#include "planner/manipulation/manipulation_domain.hpp"
#include "world/simulation.hpp"

namespace pabt::planner::manipulation {
namespace {

world::EventSpec set_battery(const char* name, double at, double level) {
  world::EventSpec e;
  e.name = name;
  e.kind = world::EventSpec::Kind::SetBattery;
  e.at_time = at;
  e.value = level;
  return e;
}

world::SceneSpec scene() {
  world::SceneSpec s;
  s.base_dir = std::string(PABT_SOURCE_DIR) + "/scenarios";
  s.robot.urdf = "robots/single_arm.urdf";
  s.robot.arm_start = {{"arm", {0.0, -1.2, 2.4, 0.3}}};
  s.events = {set_battery("drop", 0.2, 10.0), set_battery("half", 0.4, 50.0),
              set_battery("full", 0.6, 100.0)};
  return s;
}

TEST(BatteryMonitor, EveryClosureOfBatteryOkSeesOneHysteresisWhenEverItWasBound) {
  world::SceneSpec spec = scene();
  world::Simulation sim{spec};
  DomainParams params;
  params.battery_low = 20.0;
  ManipulationContext ctx{sim, params};
  Domain domain = make_manipulation_domain(ctx);
  const Literal battery_ok = parse_literal("battery_ok");
  const auto before = domain.bind(battery_ok);
  EXPECT_TRUE(before());

  ctx.advance(0.3);  // dropped to 10: low
  ASSERT_LT(sim.battery_level(), params.battery_low);
  EXPECT_FALSE(before());

  ctx.advance(0.2);  // back to 50: above the threshold, not full
  ASSERT_GT(sim.battery_level(), params.battery_low);
  EXPECT_FALSE(before());
  // Bound now, after the drop: the same answer (a closure of its own would start afresh and
  // say the battery is ok, and the plan search would disagree with the tree).
  EXPECT_FALSE(domain.bind(battery_ok)());

  ctx.advance(0.2);  // full again
  EXPECT_TRUE(before());
  EXPECT_TRUE(domain.bind(battery_ok)());
}

}  // namespace
}  // namespace pabt::planner::manipulation
