#include "executive/generate/scene_parts.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace pabt::generate {

void room(Scene& s, SceneRandom& rng, double width, double depth, double dual_arm_chance) {
  s.floor_min_x = -width / 2;
  s.floor_max_x = width / 2;
  s.floor_min_y = -depth / 2;
  s.floor_max_y = depth / 2;
  s.dual_arm = rng.chance(dual_arm_chance);
  s.start_x = s.floor_min_x + 0.8;
  s.start_y = rng.uniform(-0.4, 0.4);
  s.start_theta = 0.0;
}

void wall_with_doors(Scene& s, const std::string& name, double x,
                     std::vector<std::pair<double, double>> doors, double thickness) {
  std::sort(doors.begin(), doors.end());
  double from = s.floor_min_y;
  int piece = 1;
  auto add = [&](double lo, double hi) {
    if (hi - lo < 0.05) return;
    s.furniture.push_back({name + "_" + std::to_string(piece++),
                           {thickness, hi - lo, 0.8},
                           {x, (lo + hi) / 2, 0.4},
                           "grey"});
  };
  for (const auto& [centre, width] : doors) {
    add(from, centre - width / 2);
    from = centre + width / 2;
  }
  add(from, s.floor_max_y);
}

BoxBody& add_table(Scene& s, const std::string& name, double x, double y, double size_x,
                   double size_y, double height) {
  s.furniture.push_back({name, {size_x, size_y, height}, {x, y, height / 2}, "brown"});
  return s.furniture.back();
}

ObjectBody random_object(SceneRandom& rng, const std::string& name, const std::string& color) {
  ObjectBody o;
  o.name = name;
  o.color = color;
  const double u = rng.unit();
  if (u < 0.55) {
    o.shape = "box";
    o.size = {0.05, 0.05, 0.05};
  } else if (u < 0.75) {
    o.shape = "cylinder";
    o.radius = 0.025;
    o.length = rng.uniform(0.08, 0.14);
  } else if (u < 0.9) {
    o.shape = "sphere";
    o.radius = 0.03;
  } else {
    o.shape = "box";
    o.size = {rng.uniform(0.04, 0.06), rng.uniform(0.04, 0.06), rng.uniform(0.04, 0.08)};
  }
  return o;
}

ObjectBody& place_on_floor(Scene& s, ObjectBody o, double x, double y) {
  o.position = {x, y, o.half_height()};
  s.objects.push_back(std::move(o));
  return s.objects.back();
}

ObjectBody& place_on(Scene& s, ObjectBody o, const BoxBody& support, double x, double y) {
  o.position = {x, y, support.top() + o.half_height()};
  s.objects.push_back(std::move(o));
  return s.objects.back();
}

RegionBox& floor_region(Scene& s, const std::string& name, double x, double y, double hx,
                        double hy) {
  s.regions.push_back({name, {x - hx, y - hy, 0.0}, {x + hx, y + hy, 0.3}});
  return s.regions.back();
}

RegionBox& top_region(Scene& s, const std::string& name, const BoxBody& support, double x, double y,
                      double hx, double hy) {
  s.regions.push_back(
      {name, {x - hx, y - hy, support.top()}, {x + hx, y + hy, support.top() + 0.3}});
  return s.regions.back();
}

bool clear_spot(const Scene& s, double x, double y, double gap) {
  if (std::hypot(x - s.start_x, y - s.start_y) < gap + 0.3) return false;
  for (const auto& f : s.furniture) {
    const double dx = std::max(std::abs(x - f.centre.x) - f.size.x / 2, 0.0);
    const double dy = std::max(std::abs(y - f.centre.y) - f.size.y / 2, 0.0);
    if (std::hypot(dx, dy) < gap) return false;
  }
  for (const auto& o : s.objects) {
    if (std::hypot(x - o.position.x, y - o.position.y) < gap) return false;
  }
  for (const auto& r : s.regions) {
    const double dx = std::max({r.min.x - x, 0.0, x - r.max.x});
    const double dy = std::max({r.min.y - y, 0.0, y - r.max.y});
    if (std::hypot(dx, dy) < gap) return false;
  }
  for (const auto& m : s.movers) {
    for (const auto& w : m.waypoints) {
      if (std::hypot(x - w.x, y - w.y) < gap) return false;
    }
  }
  return true;
}

std::optional<std::pair<double, double>> free_floor_spot(const Scene& s, SceneRandom& rng,
                                                         double min_x, double min_y, double max_x,
                                                         double max_y, double gap) {
  for (int i = 0; i < 200; ++i) {
    const double x = rng.uniform(min_x, max_x), y = rng.uniform(min_y, max_y);
    if (clear_spot(s, x, y, gap)) return std::pair{x, y};
  }
  return std::nullopt;
}

std::pair<double, double> spot_or_throw(const std::optional<std::pair<double, double>>& spot) {
  if (!spot) throw std::runtime_error("no free spot");
  return *spot;
}

std::string in_region(const std::string& object, const std::string& region) {
  return "in_region(" + object + ", " + region + ")";
}

const RegionBox& region(const Scene& s, const std::string& name) {
  for (const auto& r : s.regions) {
    if (r.name == name) return r;
  }
  throw std::logic_error("generator: no region " + name);
}

Vec3 release_point(const Scene& /*s*/, const ObjectBody& o, const RegionBox& r) {
  return {(r.min.x + r.max.x) / 2, (r.min.y + r.max.y) / 2, r.min.z + o.half_height()};
}

void claim_carry(Scene& s, const std::string& object, const std::string& region_name,
                 std::vector<std::string> moved, std::vector<std::string> arms) {
  const ObjectBody* o = s.object(object);
  if (o == nullptr) throw std::logic_error("generator: no object " + object);
  const bool held = s.holding && s.holding->second == object;
  if (!held) {
    s.reaches.push_back({"grasp " + object, o->position, false, o->half_width(), arms, moved, {}});
  }
  moved.push_back(object);
  s.reaches.push_back({"place " + object + " in " + region_name,
                       release_point(s, *o, region(s, region_name)),
                       true,
                       o->half_width(),
                       arms,
                       moved,
                       {}});
}

double time_for(int carries, double metres) {
  return std::ceil((40.0 + carries * (25.0 + 2.0 * metres / 0.5)) / 10.0) * 10.0;
}

}  // namespace pabt::generate
