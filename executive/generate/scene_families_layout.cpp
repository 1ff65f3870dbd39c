// The families whose difficulty is the layout: rooms, doorways, furniture, clutter, goal
// orders, occupied goal regions.

#include <cmath>
#include <stdexcept>
#include <string>

#include "executive/generate/scene_families.hpp"
#include "executive/generate/scene_parts.hpp"

namespace pabt::generate {

namespace {

std::string nth(const std::string& stem, int i) {
  return stem + "_" + std::to_string(i);
}

}  // namespace

void build_open_room(Scene& s, SceneRandom& rng) {
  room(s, rng, rng.uniform(6.0, 7.5), rng.uniform(4.5, 5.5), 0.4);
  const int regions = rng.integer(1, 2);
  for (int r = 1; r <= regions; ++r) {
    const auto [x, y] =
        spot_or_throw(free_floor_spot(s, rng, s.floor_max_x - 1.5, s.floor_min_y + 0.9,
                                      s.floor_max_x - 0.9, s.floor_max_y - 0.9, 0.8));
    floor_region(s, nth("zone", r), x, y, 0.3, 0.3);
  }
  const int n = rng.integer(1, 3);
  for (int i = 1; i <= n; ++i) {
    const auto [x, y] =
        spot_or_throw(free_floor_spot(s, rng, s.floor_min_x + 1.6, s.floor_min_y + 0.7,
                                      s.floor_max_x - 1.9, s.floor_max_y - 0.7, 0.6));
    place_on_floor(s, random_object(rng, nth("item", i), rng.pick(kObjectColors)), x, y);
    const std::string zone = nth("zone", 1 + (i - 1) % regions);
    s.goals.push_back(in_region(nth("item", i), zone));
    claim_carry(s, nth("item", i), zone);
  }
  s.description =
      std::to_string(n) + " object(s) on the floor of an open room, each into a floor region.";
  s.max_sim_time = time_for(n, s.floor_max_x - s.floor_min_x);
}

void build_doorways(Scene& s, SceneRandom& rng) {
  room(s, rng, 7.0, 5.0, 0.4);
  const bool two_walls = rng.chance(0.4);
  const double wx = two_walls ? rng.uniform(-1.3, -0.9) : rng.uniform(-0.4, 0.4);
  std::vector<std::pair<double, double>> doors{
      {rng.uniform(-1.2, 1.2), kDoorMin + rng.uniform(0.0, 0.2)}};
  if (rng.chance(0.4)) {
    const double y = doors[0].first > 0 ? rng.uniform(-1.6, doors[0].first - 1.6)
                                        : rng.uniform(doors[0].first + 1.6, 1.6);
    doors.push_back({y, kDoorMin + rng.uniform(0.0, 0.2)});
  }
  std::string widths;
  for (const auto& d : doors)
    widths += (widths.empty() ? "" : ", ") + number(d.second, 2) + " m";
  wall_with_doors(s, "wall_a", wx, doors);
  double last = wx;
  if (two_walls) {
    last = wx + rng.uniform(1.7, 2.1);
    const double w = kDoorMin + rng.uniform(0.0, 0.2);
    wall_with_doors(s, "wall_b", last, {{rng.uniform(-1.2, 1.2), w}});
    widths += "; second wall " + number(w, 2) + " m";
  }
  const bool reverse = rng.chance(0.3);  // the object beyond the walls, the region at home
  const int n = rng.integer(1, 2);
  const auto [rx, ry] =
      reverse ? spot_or_throw(free_floor_spot(s, rng, s.floor_min_x + 1.0, s.floor_min_y + 0.8,
                                              wx - 0.8, s.floor_max_y - 0.8, 0.7))
              : spot_or_throw(free_floor_spot(s, rng, last + 1.0, s.floor_min_y + 0.8,
                                              s.floor_max_x - 0.8, s.floor_max_y - 0.8, 0.7));
  floor_region(s, "goal_zone", rx, ry, 0.3, 0.3);
  for (int i = 1; i <= n; ++i) {
    const auto [x, y] =
        reverse ? spot_or_throw(free_floor_spot(s, rng, last + 0.8, s.floor_min_y + 0.7,
                                                s.floor_max_x - 0.8, s.floor_max_y - 0.7, 0.6))
                : spot_or_throw(free_floor_spot(s, rng, s.floor_min_x + 1.5, s.floor_min_y + 0.7,
                                                wx - 0.8, s.floor_max_y - 0.7, 0.6));
    place_on_floor(s, random_object(rng, nth("item", i), rng.pick(kObjectColors)), x, y);
    s.goals.push_back(in_region(nth("item", i), "goal_zone"));
    claim_carry(s, nth("item", i), "goal_zone");
  }
  s.reasons.push_back("doorway widths " + widths + " (the base needs 0.72 m)");
  s.description = std::string(two_walls ? "Two walls" : "A wall") + " with doorways of " + widths +
                  " between the objects and the goal zone.";
  s.max_sim_time = time_for(n, 9.0);
}

void build_furniture(Scene& s, SceneRandom& rng) {
  room(s, rng, 7.0, 5.5, 0.4);
  BoxBody& t1 = add_table(s, "table", rng.uniform(-0.6, 0.4), rng.uniform(-1.4, -0.7),
                          rng.uniform(0.6, 1.2), rng.uniform(0.5, 0.9), rng.uniform(0.4, 0.8));
  const BoxBody table = t1;
  const double depth = rng.uniform(0.3, 0.4);
  BoxBody& sh = add_table(s, "shelf", rng.uniform(0.6, 1.6), s.floor_max_y - depth / 2,
                          rng.uniform(0.8, 1.3), depth, rng.uniform(0.4, 0.8));
  sh.color = "white";
  const BoxBody shelf = sh;
  const bool second_table = rng.chance(0.5);
  BoxBody side{};
  if (second_table) {
    side = add_table(s, "side_table", rng.uniform(1.8, 2.4), rng.uniform(-1.6, -0.6),
                     rng.uniform(0.5, 0.8), rng.uniform(0.5, 0.7), rng.uniform(0.4, 0.8));
  }
  // An object near one of the table's edges: 5-12 cm in from it.
  const int edge = rng.integer(0, 3);
  const double inset = rng.uniform(0.05, 0.12);
  double x = table.centre.x, y = table.centre.y;
  const double ax = table.size.x / 2 - 0.08, ay = table.size.y / 2 - 0.08;
  if (edge == 0) {
    x += table.size.x / 2 - inset;
    y += rng.uniform(-ay, ay);
  }
  if (edge == 1) {
    x -= table.size.x / 2 - inset;
    y += rng.uniform(-ay, ay);
  }
  if (edge == 2) {
    y += table.size.y / 2 - inset;
    x += rng.uniform(-ax, ax);
  }
  if (edge == 3) {
    y -= table.size.y / 2 - inset;
    x += rng.uniform(-ax, ax);
  }
  place_on(s, random_object(rng, "item_1", rng.pick(kObjectColors)), table, x, y);
  const double shelf_hx = shelf.size.x / 2 - 0.1, shelf_hy = shelf.size.y / 2 - 0.08;
  top_region(s, "shelf_top", shelf, shelf.centre.x, shelf.centre.y, shelf_hx, shelf_hy);
  s.goals.push_back(in_region("item_1", "shelf_top"));
  claim_carry(s, "item_1", "shelf_top");
  int n = 1;
  if (rng.chance(0.6)) {
    // One at the back of the shelf (near the wall) or at its front, to the table or the floor.
    const bool back = rng.chance(0.6);
    const double sy = back ? shelf.centre.y + shelf.size.y / 2 - rng.uniform(0.05, 0.09)
                           : shelf.centre.y - shelf.size.y / 2 + rng.uniform(0.05, 0.09);
    const double sx =
        shelf.centre.x + (rng.chance(0.5) ? 1 : -1) * rng.uniform(shelf_hx * 0.6, shelf_hx + 0.05);
    place_on(s, random_object(rng, "item_2", rng.pick(kObjectColors)), shelf, sx, sy);
    if (second_table) {
      top_region(s, "side_top", side, side.centre.x, side.centre.y, side.size.x / 2 - 0.1,
                 side.size.y / 2 - 0.1);
      s.goals.push_back(in_region("item_2", "side_top"));
      claim_carry(s, "item_2", "side_top", {"item_1"});
    } else {
      const auto [fx, fy] = spot_or_throw(
          free_floor_spot(s, rng, 1.0, s.floor_min_y + 0.8, s.floor_max_x - 0.8, 0.8, 0.7));
      floor_region(s, "floor_zone", fx, fy, 0.3, 0.3);
      s.goals.push_back(in_region("item_2", "floor_zone"));
      claim_carry(s, "item_2", "floor_zone", {"item_1"});
    }
    s.reasons.push_back(std::string("item_2 stands at the ") + (back ? "back" : "front") +
                        " of the shelf");
    ++n;
  }
  s.reasons.push_back("table " + number(table.size.z, 2) + " m high, item_1 " + number(inset, 2) +
                      " m in from an edge; shelf " + number(shelf.size.z, 2) + " m high, " +
                      number(shelf.size.y, 2) + " m deep");
  s.description = "A table " + number(table.size.z, 2) + " m high and a shelf " +
                  number(shelf.size.z, 2) +
                  " m high against the north wall; objects near their edges and backs.";
  s.max_sim_time = time_for(n, 7.0);
}

void build_clutter(Scene& s, SceneRandom& rng) {
  room(s, rng, 7.0, 5.0, 0.4);
  const double wx = rng.uniform(-0.3, 0.5), thickness = rng.uniform(0.1, 0.4);
  const double dy = rng.uniform(-1.0, 1.0), dw = rng.uniform(0.9, 1.1);
  wall_with_doors(s, "wall", wx, {{dy, dw}}, thickness);
  const int blockers = rng.integer(1, 2);
  std::vector<std::string> names;
  for (int b = 1; b <= blockers; ++b) {
    ObjectBody o;
    o.name = nth("blocker", b);
    o.size = {0.06, 0.06, 0.06};
    o.color = "blue";
    const double bx = blockers == 1 ? wx : wx + (b == 1 ? -0.13 : 0.13);
    place_on_floor(s, o, bx + rng.uniform(-0.05, 0.05), dy + rng.uniform(-0.12, 0.12));
    names.push_back(o.name);
  }
  const auto [rx, ry] = spot_or_throw(free_floor_spot(
      s, rng, wx + 1.2, s.floor_min_y + 0.8, s.floor_max_x - 0.8, s.floor_max_y - 0.8, 0.7));
  floor_region(s, "goal_zone", rx, ry, 0.3, 0.3);
  if (rng.chance(0.6)) {
    // Clutter inside the region, in a corner: placements must avoid it.
    ObjectBody c;
    c.name = "clutter_1";
    c.color = "grey";
    place_on_floor(s, c, rx + (rng.chance(0.5) ? 0.2 : -0.2), ry + (rng.chance(0.5) ? 0.2 : -0.2));
    s.reasons.push_back("clutter_1 stands in a corner of goal_zone; its centre stays free");
  }
  const int n = rng.integer(1, 2);
  std::vector<std::string> moved = names;
  for (int i = 1; i <= n; ++i) {
    const auto [x, y] = spot_or_throw(free_floor_spot(
        s, rng, s.floor_min_x + 1.5, s.floor_min_y + 0.7, wx - 1.0, s.floor_max_y - 0.7, 0.6));
    place_on_floor(s, random_object(rng, nth("item", i), rng.pick(kObjectColors)), x, y);
    s.goals.push_back(in_region(nth("item", i), "goal_zone"));
  }
  for (const auto& b : names) {
    const ObjectBody* o = s.object(b);
    s.reaches.push_back(
        {"grasp " + b + " from the robot's side", o->position, false, o->half_width(), {}, {}, {}});
  }
  for (int i = 1; i <= n; ++i)
    claim_carry(s, nth("item", i), "goal_zone", moved);
  CutClaim cut;
  cut.what = "the blocker(s) in the " + number(dw, 2) + " m doorway cut every route to goal_zone";
  cut.target = release_point(s, *s.object("item_1"), region(s, "goal_zone"));
  cut.blockers = names;
  s.cuts.push_back(cut);
  s.description = std::to_string(blockers) + " cube(s) in the only doorway, to be cleared before " +
                  std::to_string(n) + " object(s) can go to the goal zone.";
  s.max_sim_time = time_for(n + blockers, 8.0);
}

namespace {

// The paper's conflict: the single hand holds the object the goal needs, and a blocker in the
// doorway must be carried off first.
void held_and_blocker(Scene& s, SceneRandom& rng) {
  room(s, rng, 7.0, 5.0, 0.0);
  const double dy = rng.uniform(-0.8, 0.8), dw = kDoorMin + rng.uniform(0.0, 0.15);
  wall_with_doors(s, "wall", 0.0, {{dy, dw}});
  ObjectBody cube;
  cube.name = "cube";
  cube.color = "green";
  cube.position = {s.start_x + 0.4, s.start_y, 0.4};
  s.objects.push_back(cube);
  s.holding = std::pair{std::string("arm"), std::string("cube")};
  ObjectBody blocker;
  blocker.name = "blocker";
  blocker.size = {0.06, 0.06, 0.06};
  blocker.color = "blue";
  place_on_floor(s, blocker, rng.uniform(-0.05, 0.05), dy + rng.uniform(-0.12, 0.12));
  const auto [rx, ry] = spot_or_throw(free_floor_spot(
      s, rng, 1.5, s.floor_min_y + 0.8, s.floor_max_x - 0.8, s.floor_max_y - 0.8, 0.7));
  floor_region(s, "goal_zone", rx, ry, 0.3, 0.3);
  s.goals.push_back(in_region("cube", "goal_zone"));
  s.reaches.push_back({"grasp blocker from the robot's side",
                       s.object("blocker")->position,
                       false,
                       0.03,
                       {},
                       {},
                       {}});
  claim_carry(s, "cube", "goal_zone", {"blocker"});
  CutClaim cut;
  cut.what = "blocker cuts every route to goal_zone";
  cut.target = release_point(s, cube, region(s, "goal_zone"));
  cut.blockers = {"blocker"};
  s.cuts.push_back(cut);
  s.reasons.push_back(
      "the single hand holds cube: it must put cube down to carry the blocker off "
      "the doorway, then pick cube again (a conflict)");
  s.description = "The robot holds the cube; a blocker in the " + number(dw, 2) +
                  " m doorway needs the only hand: put down, clear, pick again.";
  s.max_sim_time = time_for(2, 8.0);
}

// Goals into a dead-end alcove as narrow as the base, listed outer first: an object placed in
// an outer region first would shut the robot out of the inner ones.
void alcove_order(Scene& s, SceneRandom& rng) {
  room(s, rng, 7.0, 5.0, 0.3);
  const int k = rng.integer(2, 3);
  const double w = rng.uniform(0.82, 0.95), length = 0.9 + 0.55 * k;
  const double xb = s.floor_max_x, xm = xb - length, ay = rng.uniform(-1.0, 1.0);
  s.furniture.push_back(
      {"alcove_north", {length, 0.1, 0.8}, {(xm + xb) / 2, ay + w / 2 + 0.05, 0.4}, "grey"});
  s.furniture.push_back(
      {"alcove_south", {length, 0.1, 0.8}, {(xm + xb) / 2, ay - w / 2 - 0.05, 0.4}, "grey"});
  // bay_1 is the innermost.
  for (int j = 0; j < k; ++j)
    floor_region(s, nth("bay", j + 1), xb - 0.25 - 0.55 * j, ay, 0.12, 0.1);
  for (int i = 1; i <= k; ++i) {
    const auto [x, y] = spot_or_throw(free_floor_spot(
        s, rng, s.floor_min_x + 1.5, s.floor_min_y + 0.7, xm - 1.0, s.floor_max_y - 0.7, 0.6));
    ObjectBody o;
    o.name = nth("item", i);
    o.color = rng.pick(kObjectColors);
    place_on_floor(s, o, x, y);
  }
  // Goals outer first: item_i into bay_(k+1-i)... written so that the listed order is wrong.
  for (int i = 1; i <= k; ++i)
    s.goals.push_back(in_region(nth("item", i), nth("bay", k + 1 - i)));
  // The witness order: innermost bay first (item_k into bay_1), each later reach with the
  // objects already placed standing in their bays.
  std::vector<std::string> moved;
  std::vector<std::pair<Vec3, double>> placed;
  for (int i = k; i >= 1; --i) {
    const std::string item = nth("item", i), bay = nth("bay", k + 1 - i);
    const ObjectBody* o = s.object(item);
    s.reaches.push_back({"grasp " + item, o->position, false, o->half_width(), {}, moved, placed});
    moved.push_back(item);
    const Vec3 p = release_point(s, *o, region(s, bay));
    s.reaches.push_back(
        {"place " + item + " in " + bay, p, true, o->half_width(), {}, moved, placed});
    placed.push_back({p, o->half_width()});
  }
  CutClaim cut;
  cut.what = "item_1 placed in bay_" + std::to_string(k) + " first cuts every route to bay_1";
  cut.target = release_point(s, *s.object("item_" + std::to_string(k)), region(s, "bay_1"));
  cut.discs = {{release_point(s, *s.object("item_1"), region(s, nth("bay", k))), 0.025}};
  cut.moved = moved;
  s.cuts.push_back(cut);
  s.reasons.push_back("the goals are listed outer bay first; only the order innermost first works");
  s.description = std::to_string(k) + " objects into the bays of a dead-end alcove " +
                  number(w, 2) + " m wide, goals listed in the order that would shut the alcove.";
  s.max_sim_time = time_for(k, 9.0);
}

}  // namespace

void build_conflicts(Scene& s, SceneRandom& rng) {
  if (rng.chance(0.5)) {
    held_and_blocker(s, rng);
  } else {
    alcove_order(s, rng);
  }
}

void build_occupied_goal(Scene& s, SceneRandom& rng) {
  room(s, rng, 7.0, 5.0, 0.4);
  const bool on_table = rng.chance(0.5);
  double rx = 0, ry = 0;
  ObjectBody occupant;
  occupant.name = "occupant";
  occupant.color = "grey";
  if (on_table) {
    const BoxBody& t =
        add_table(s, "table", rng.uniform(1.4, 2.0), rng.uniform(-1.0, 1.0), rng.uniform(0.6, 1.0),
                  rng.uniform(0.5, 0.8), rng.uniform(0.4, 0.8));
    rx = t.centre.x - t.size.x / 2 + rng.uniform(0.12, 0.2);
    ry = t.centre.y + rng.uniform(-0.15, 0.15);
    top_region(s, "spot", t, rx, ry, 0.04, 0.04);
    place_on(s, occupant, t, rx, ry);
  } else {
    const auto p = spot_or_throw(free_floor_spot(s, rng, 1.0, s.floor_min_y + 0.8,
                                                 s.floor_max_x - 0.9, s.floor_max_y - 0.8, 0.7));
    rx = p.first;
    ry = p.second;
    floor_region(s, "spot", rx, ry, 0.04, 0.04);
    place_on_floor(s, occupant, rx, ry);
  }
  const auto [x, y] = spot_or_throw(free_floor_spot(
      s, rng, s.floor_min_x + 1.5, s.floor_min_y + 0.7, 0.0, s.floor_max_y - 0.7, 0.6));
  ObjectBody target;
  target.name = "item";
  target.color = rng.pick(kObjectColors);
  place_on_floor(s, target, x, y);
  s.goals.push_back(in_region("item", "spot"));
  const bool occupant_goal = rng.chance(0.5);
  s.reaches.push_back({"grasp occupant", s.object("occupant")->position, false, 0.025, {}, {}, {}});
  if (occupant_goal) {
    const auto [ox, oy] = spot_or_throw(free_floor_spot(
        s, rng, -1.0, s.floor_min_y + 0.8, s.floor_max_x - 0.9, s.floor_max_y - 0.8, 0.8));
    floor_region(s, "store", ox, oy, 0.3, 0.3);
    s.goals.push_back(in_region("occupant", "store"));
    claim_carry(s, "occupant", "store");
    s.reasons.push_back("occupant has its own goal, listed second: it must go to store first");
  } else {
    const auto [ox, oy] = spot_or_throw(free_floor_spot(
        s, rng, -1.5, s.floor_min_y + 0.8, s.floor_max_x - 1.0, s.floor_max_y - 0.8, 0.8));
    s.reaches.push_back({"set occupant aside at (" + number(ox, 2) + ", " + number(oy, 2) + ")",
                         {ox, oy, 0.025},
                         true,
                         0.025,
                         {},
                         {"occupant"},
                         {}});
    s.reasons.push_back("occupant has no goal: it must be moved aside (make room) first");
  }
  claim_carry(s, "item", "spot", {"occupant"});
  s.reasons.push_back(std::string("spot (on the ") + (on_table ? "table" : "floor") +
                      ") is an 8 cm square for the centre: with occupant at its centre no 5 cm "
                      "cube fits, empty it takes one");
  s.description = std::string("A goal spot on the ") + (on_table ? "table" : "floor") +
                  " that only one object fits, occupied by another.";
  s.max_sim_time = time_for(2, 7.0);
}

}  // namespace pabt::generate
