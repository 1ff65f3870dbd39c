// The families whose difficulty is what happens during the run: movers, faults, events.

#include <cmath>
#include <stdexcept>
#include <string>

#include "executive/generate/scene_families.hpp"
#include "executive/generate/scene_parts.hpp"

namespace pabt::generate {

namespace {

// One object on the west half, one floor region at the east side: the common task of the
// dynamic families. The object is at least `min_x` east of the floor's west edge.
void carry_task(Scene& s, SceneRandom& rng, const std::string& object, double min_x) {
  const auto [rx, ry] =
      spot_or_throw(free_floor_spot(s, rng, s.floor_max_x - 1.4, s.floor_min_y + 0.9,
                                    s.floor_max_x - 0.9, s.floor_max_y - 0.9, 0.8));
  floor_region(s, "goal_zone", rx, ry, 0.3, 0.3);
  const auto [x, y] = spot_or_throw(free_floor_spot(
      s, rng, s.floor_min_x + min_x, s.floor_min_y + 0.7, -0.3, s.floor_max_y - 0.7, 0.6));
  place_on_floor(s, random_object(rng, object, rng.pick(kObjectColors)), x, y);
  s.goals.push_back(in_region(object, "goal_zone"));
}

}  // namespace

void build_movers(Scene& s, SceneRandom& rng) {
  room(s, rng, 7.0, 5.0, 0.4);
  carry_task(s, rng, "item", 1.4);
  const RegionBox& goal = region(s, "goal_zone");
  const ObjectBody& item = *s.object("item");
  const double gx = (goal.min.x + goal.max.x) / 2, gy = (goal.min.y + goal.max.y) / 2;
  MoverBody cart;
  cart.name = "cart";
  cart.speed = rng.uniform(0.25, 0.45);
  const double south = s.floor_min_y + 0.4, north = s.floor_max_y - 0.4;
  const int kind = rng.integer(0, 2);
  double wait = 0.0;
  if (kind == 0) {
    // Back and forth across the carry's route.
    const double mx = rng.uniform(item.position.x + 0.9, gx - 1.0);
    cart.waypoints = {{mx, south, 0.06}, {mx, north, 0.06}};
    cart.mode = "back_and_forth";
    cart.start_time = rng.uniform(0.0, 5.0);
    s.reasons.push_back("the cart crosses the route back and forth at x = " + number(mx, 2) +
                        ", never stopping");
    s.description = "A cart crosses the route back and forth while the robot carries the object.";
  } else {
    // Stops on the carry's route (kind 1) or on the goal region (kind 2) for a while.
    wait = rng.uniform(6.0, 15.0);
    const double mx = kind == 1 ? rng.uniform(item.position.x + 0.9, gx - 1.0) : gx;
    const double my = kind == 1
                          ? item.position.y + (gy - item.position.y) * (mx - item.position.x) /
                                                  (gx - item.position.x)
                          : gy;
    const bool from_south = rng.chance(0.5);
    cart.waypoints = {{mx, from_south ? south : north, 0.06},
                      {mx, my, 0.06},
                      {mx, from_south ? north : south, 0.06}};
    cart.start_time = rng.uniform(2.0, 10.0);
    const std::string where = kind == 1 ? "route" : "goal_zone";
    s.events.push_back("{name: cart_stops, when: {mover_at: cart, waypoint: 1}, stop_mover: cart}");
    s.events.push_back("{name: cart_leaves, when: {mover_at: cart, waypoint: 1}, delay: " +
                       number(wait, 1) + ", start_mover: cart}");
    s.reasons.push_back("the cart stops on the " + where + " at (" + number(mx, 2) + ", " +
                        number(my, 2) + ") for " + number(wait, 1) +
                        " s, then drives on out of the way");
    s.description = "A cart stops on the " + where + " for " + number(wait, 1) + " s, then leaves.";
  }
  s.movers.push_back(cart);
  claim_carry(s, "item", "goal_zone");
  s.max_sim_time = time_for(1, 8.0) + wait + 30.0;
}

void build_parked_mover(Scene& s, SceneRandom& rng) {
  room(s, rng, 7.0, 5.0, 0.4);
  const double dy = rng.uniform(-1.0, 1.0), dw = kDoorMin + rng.uniform(0.02, 0.2);
  wall_with_doors(s, "wall", 0.0, {{dy, dw}});
  const auto [rx, ry] =
      spot_or_throw(free_floor_spot(s, rng, s.floor_max_x - 1.2, s.floor_min_y + 0.9,
                                    s.floor_max_x - 0.9, s.floor_max_y - 0.9, 0.8));
  floor_region(s, "goal_zone", rx, ry, 0.3, 0.3);
  const auto [x, y] = spot_or_throw(free_floor_spot(s, rng, 1.0, s.floor_min_y + 0.7,
                                                    s.floor_max_x - 1.8, s.floor_max_y - 0.7, 0.6));
  place_on_floor(s, random_object(rng, "cube", rng.pick(kObjectColors)), x, y);
  s.goals.push_back(in_region("cube", "goal_zone"));
  MoverBody cart;
  cart.name = "cart";
  cart.radius = 0.25;
  cart.speed = 0.4;
  const double side = dy > 0 ? -1.0 : 1.0;
  cart.waypoints = {{0.7, dy + side * 1.0, 0.06}, {0.0, dy, 0.06}};
  s.movers.push_back(cart);
  CutClaim cut;
  cut.what = "cart parked in the " + number(dw, 2) + " m doorway at (0, " + number(dy, 2) +
             ") cuts every route to cube";
  cut.target = s.object("cube")->position;
  cut.discs = {{{0.0, dy, 0.0}, cart.radius}};
  s.cuts.push_back(cut);
  s.reasons.push_back(
      "the cart drives into the only doorway in about 3 s and parks there for good "
      "(mode once); the robot needs more than 5 s to get there");
  s.reasons.push_back(
      "expected: unachievable, the report naming the route to cube "
      "(path_clear(cube)) and the cart that blocks it");
  s.expect_outcome = "unachievable";
  s.unachievable_condition = "path_clear(cube)";
  s.description =
      "A cart parks for good in the only doorway between the robot and the cube: "
      "unachievable.";
  s.max_sim_time = 240;
}

void build_faults(Scene& s, SceneRandom& rng) {
  const int kind = rng.integer(0, 2);
  room(s, rng, 7.0, 5.0, kind == 2 ? 1.0 : 0.4);
  // At least 2.1 m from the start: 1.6 m or more of driving (3 s at 0.5 m/s) before a grasp.
  carry_task(s, rng, "item", 2.9);
  std::vector<std::string> arms;
  if (kind == 0) {
    const int attempt = rng.integer(1, 2);
    s.faults.push_back("{name: grasp_fails, action_fails: {action: Pick, on_attempt: " +
                       std::to_string(attempt) + "}}");
    s.expect_facts.push_back("{fault_fired: grasp_fails}");
    s.reasons.push_back("Pick's attempt " + std::to_string(attempt) +
                        " fails: the retry or the side grasp follows");
    s.description = "A grasp fails (attempt " + std::to_string(attempt) + ").";
  } else if (kind == 1) {
    const double after = rng.uniform(1.5, 3.0);
    s.faults.push_back("{name: item_slips, slip: {object: item, after: " + number(after, 2) +
                       ", count: 1}}");
    s.expect_facts.push_back("{fault_fired: item_slips}");
    s.reasons.push_back("item slips " + number(after, 2) +
                        " s after its grasp, once: it lies on the floor "
                        "of the route and is picked up again");
    s.description = "The object slips out of the gripper on the way.";
  } else {
    const double at = rng.uniform(0.5, 2.0);
    s.faults.push_back("{name: left_arm_breaks, arm_breaks: {arm: left, at: " + number(at, 2) +
                       "}}");
    s.expect_facts.push_back("{fault_fired: left_arm_breaks}");
    arms = {"right"};
    s.reasons.push_back("the left arm breaks at " + number(at, 2) +
                        " s, before the base can be in reach of item; the right arm reaches "
                        "everything (the claims below use it alone)");
    s.description = "The left arm breaks before the first grasp; the right arm does the task.";
  }
  if (kind != 1 && rng.chance(0.3)) {
    s.faults.push_back("{name: item_slips, slip: {object: item, after: 2.0, count: 1}}");
    s.reasons.push_back("item also slips once, 2 s after a grasp");
  }
  claim_carry(s, "item", "goal_zone", {}, arms);
  s.max_sim_time = time_for(2, 8.0);
}

void build_events(Scene& s, SceneRandom& rng) {
  room(s, rng, 7.0, 5.0, 0.4);
  const auto [rx, ry] =
      spot_or_throw(free_floor_spot(s, rng, s.floor_max_x - 1.4, s.floor_min_y + 0.9,
                                    s.floor_max_x - 0.9, s.floor_max_y - 0.9, 0.8));
  floor_region(s, "bin", rx, ry, 0.3, 0.3);
  for (int i = 1; i <= 2; ++i) {
    const auto [x, y] = spot_or_throw(free_floor_spot(
        s, rng, s.floor_min_x + 2.0, s.floor_min_y + 0.7, 0.8, s.floor_max_y - 0.7, 0.7));
    ObjectBody& o =
        place_on_floor(s, random_object(rng, "parcel_" + std::to_string(i), "yellow"), x, y);
    o.tags = {"parcel"};
  }
  s.goals.push_back("{for_each: parcel, goal: \"in_region(_, bin)\"}");
  bool taken = rng.chance(0.5), moved = rng.chance(0.5), added = rng.chance(0.5);
  if (!taken && !moved && !added) added = true;
  if (taken && moved) moved = false;  // both would act on parcel_2
  int carries = 2;
  if (taken) {
    const double at = rng.uniform(3.0, 12.0);
    s.events.push_back("{name: parcel_2_taken, at: " + number(at, 1) +
                       ", remove_object: parcel_2}");
    s.expect_facts.push_back("{event_fired: parcel_2_taken}");
    s.reasons.push_back("parcel_2 is taken away at " + number(at, 1) +
                        " s: its goal counts as done");
    --carries;
  }
  std::vector<std::pair<std::string, Vec3>> late;  // objects somewhere the file does not show
  if (moved) {
    const auto [x, y] = spot_or_throw(free_floor_spot(
        s, rng, s.floor_min_x + 1.5, s.floor_min_y + 0.7, 0.8, s.floor_max_y - 0.7, 0.7));
    const ObjectBody& o = *s.object("parcel_2");
    const Vec3 p{x, y, o.half_height()};
    s.events.push_back(
        "{name: parcel_2_moved, when: {robot_near: parcel_2, distance: 1.2}, teleport_object: "
        "{object: parcel_2, position: [" +
        number(x) + ", " + number(y) + ", " + number(p.z) + "]}}");
    s.expect_facts.push_back("{event_fired: parcel_2_moved}");
    s.reasons.push_back(
        "parcel_2 is put elsewhere when the robot comes within 1.2 m of it (before "
        "any arm reaches it)");
    late.push_back({"parcel_2", p});
  }
  if (added) {
    const auto [x, y] = spot_or_throw(free_floor_spot(
        s, rng, s.floor_min_x + 1.5, s.floor_min_y + 0.7, 0.8, s.floor_max_y - 0.7, 0.7));
    const double at = rng.uniform(3.0, 10.0);
    s.events.push_back(
        "{name: parcel_3_arrives, at: " + number(at, 1) +
        ", add_object: {name: parcel_3, shape: box, size: [0.05, 0.05, 0.05], position: [" +
        number(x) + ", " + number(y) + ", 0.025], color: yellow, tags: [parcel]}}");
    s.expect_facts.push_back("{event_fired: parcel_3_arrives}");
    s.reasons.push_back("parcel_3 is added at " + number(at, 1) + " s: a new goal");
    late.push_back({"parcel_3", {x, y, 0.025}});
    ++carries;
  }
  claim_carry(s, "parcel_1", "bin");
  if (!taken && !moved) claim_carry(s, "parcel_2", "bin", {"parcel_1"});
  const Vec3 bin_point = release_point(s, *s.object("parcel_1"), region(s, "bin"));
  for (const auto& [name, p] : late) {
    s.reaches.push_back(
        {"grasp " + name + " where the event puts it", p, false, 0.025, {}, {"parcel_2"}, {}});
    s.reaches.push_back(
        {"place " + name + " in bin", bin_point, true, 0.025, {}, {"parcel_1", "parcel_2"}, {}});
  }
  s.description = "Two parcels to the bin while parcels are taken, put elsewhere or added.";
  s.max_sim_time = time_for(carries, 8.0) + 20.0;
}

}  // namespace pabt::generate
