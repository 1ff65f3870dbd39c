#include "executive/world_recorder.hpp"

#include <cmath>
#include <functional>

#include <nlohmann/json.hpp>

#include "bt/action.hpp"
#include "bt/dot_export.hpp"
#include "bt/traversal.hpp"
#include "executive/pose_json.hpp"

namespace pabt::executive {

namespace {

using Json = nlohmann::ordered_json;

using pose_json::mm;
using pose_json::pose7;
using pose_json::rounded;

Json vec(const Eigen::Vector3d& v) {
  return Json::array({mm(v.x()), mm(v.y()), mm(v.z())});
}
Json vec2(const Eigen::Vector2d& v) {
  return Json::array({mm(v.x()), mm(v.y())});
}

Json colour(const world::Color& c) {
  return Json::array({rounded(c.r, 1e3), rounded(c.g, 1e3), rounded(c.b, 1e3), rounded(c.a, 1e3)});
}

Json shape(const world::Shape& s) {
  switch (s.type) {
    case world::ShapeType::Box:
      return Json{{"type", "box"}, {"size", vec(s.size)}};
    case world::ShapeType::Sphere:
      return Json{{"type", "sphere"}, {"radius", mm(s.radius)}};
    case world::ShapeType::Cylinder:
      return Json{{"type", "cylinder"}, {"radius", mm(s.radius)}, {"length", mm(s.length)}};
  }
  return Json{};
}

Json object_json(const world::ObjectSpec& o) {
  return Json{{"name", o.name}, {"shape", shape(o.shape)}, {"color", colour(o.color)}};
}

Json robot_json(const world::RobotModel& robot, const std::vector<std::size_t>& drawn) {
  Json links = Json::array();
  for (std::size_t i : drawn) {
    const world::LinkModel& l = robot.link(i);
    Json collisions = Json::array();
    for (const world::LinkCollision& c : l.collisions)
      collisions.push_back(Json{{"shape", shape(c.shape)}, {"origin", pose7(c.shape_pose())}});
    links.push_back(Json{{"name", l.name},
                         {"parent", l.parent < 0 ? "" : robot.link(l.parent).name},
                         {"arm", l.arm < 0 ? "" : robot.arm(l.arm).name},
                         {"collisions", std::move(collisions)}});
  }
  Json arms = Json::array();
  for (const world::ArmModel& a : robot.arms()) {
    Json joints = Json::array();
    for (const world::JointModel& j : a.joints)
      joints.push_back(j.name);
    arms.push_back(Json{
        {"name", a.name}, {"joints", std::move(joints)}, {"tcp", robot.link(a.tcp_link).name}});
  }
  return Json{{"name", robot.name()}, {"links", std::move(links)}, {"arms", std::move(arms)}};
}

Json scene_json(const Scenario& scenario, const world::Simulation& sim,
                const std::vector<std::size_t>& drawn) {
  const world::SceneSpec& s = sim.spec();
  Json j{{"type", "scene"},
         {"floor", Json{{"min", vec2(s.physics.floor_min)}, {"max", vec2(s.physics.floor_max)}}}};
  Json furniture = Json::array();
  for (const world::FurnitureSpec& f : s.furniture) {
    furniture.push_back(Json{{"name", f.name},
                             {"size", vec(f.size)},
                             {"position", vec(f.position)},
                             {"yaw", rounded(f.yaw, 1e3)},
                             {"pitch", rounded(f.pitch, 1e3)},
                             {"roll", rounded(f.roll, 1e3)},
                             {"color", colour(f.color)}});
  }
  j["furniture"] = std::move(furniture);
  Json regions = Json::array();
  for (const world::RegionSpec& r : s.regions)
    regions.push_back(Json{{"name", r.name}, {"min", vec(r.min)}, {"max", vec(r.max)}});
  j["regions"] = std::move(regions);
  if (s.charger) {
    j["charger"] = Json{{"name", s.charger->name},
                        {"position", vec2(s.charger->position)},
                        {"radius", mm(s.charger->radius)}};
  }
  // The objects events add later are drawn from their first pose sample on.
  Json objects = Json::array();
  for (const world::ObjectSpec& o : s.objects)
    objects.push_back(object_json(o));
  for (const world::EventSpec& e : scenario.world.events) {
    if (e.kind == world::EventSpec::Kind::AddObject) objects.push_back(object_json(e.new_object));
  }
  j["objects"] = std::move(objects);
  Json movers = Json::array();
  for (const world::MoverSpec& m : s.movers) {
    Json waypoints = Json::array();
    for (const auto& w : m.waypoints)
      waypoints.push_back(vec(w));
    movers.push_back(Json{{"name", m.name},
                          {"shape", shape(m.shape)},
                          {"color", colour(m.color)},
                          {"waypoints", std::move(waypoints)}});
  }
  j["movers"] = std::move(movers);
  j["robot"] = robot_json(sim.robot(), drawn);
  return j;
}

// A hash of the attached tree's structure (ids, parents, child order): the node table is
// written again only when it changes.
std::uint64_t structure_signature(const bt::Tree& tree) {
  std::uint64_t h = 1469598103934665603ull;
  const auto mix = [&h](std::uint64_t v) { h = (h ^ v) * 1099511628211ull; };
  if (tree.root() == nullptr) return h;
  bt::for_each_preorder(static_cast<const bt::Node&>(*tree.root()),
                        [&](const bt::Node& n, std::size_t depth) {
                          mix(n.id());
                          mix(depth);
                        });
  return h;
}

Json tree_json(const bt::Tree& tree, double t) {
  Json nodes = Json::array();
  if (tree.root() != nullptr) {
    bt::for_each_preorder(
        static_cast<const bt::Node&>(*tree.root()), [&](const bt::Node& n, std::size_t) {
          const bt::Node* p = n.parent();
          const std::string label = bt::dot_label(n);
          Json row = Json::array({n.id(), p == nullptr ? Json(nullptr) : Json(p->id()),
                                  std::string(to_string(n.kind())), std::string(n.name())});
          if (label != n.name()) row.push_back(label);
          nodes.push_back(std::move(row));
        });
  }
  return Json{{"type", "tree"}, {"t", TraceWriter::time(t)}, {"nodes", std::move(nodes)}};
}

// The place a drive goes to: the last argument of MoveTo(arm, place) or GoTo(place).
std::optional<std::string> drive_place(const bt::Action& action) {
  const std::string_view type = action.type_id();
  if (type != "MoveTo" && type != "GoTo") return std::nullopt;
  const std::string name(action.name());
  const auto open = name.find('('), close = name.rfind(')');
  if (open == std::string::npos || close == std::string::npos || close < open) return std::nullopt;
  std::string args = name.substr(open + 1, close - open - 1);
  const auto comma = args.rfind(',');
  if (comma != std::string::npos) args = args.substr(comma + 1);
  while (!args.empty() && args.front() == ' ')
    args.erase(args.begin());
  return args;
}

std::string position_text(const Eigen::Vector3d& p) {
  char buf[96];
  std::snprintf(buf, sizeof buf, "(%.3f, %.3f, %.3f)", p.x(), p.y(), p.z());
  return buf;
}

}  // namespace

WorldRecorder::WorldRecorder(TraceWriter& trace, const world::Simulation& sim,
                             const planner::manipulation::ManipulationContext& ctx,
                             const bt::Tree& tree, double poses_hz)
    : trace_(trace), sim_(sim), ctx_(ctx), tree_(tree), poses_hz_(poses_hz) {
  const auto links = sim.robot().links();
  for (std::size_t i = 0; i < links.size(); ++i) {
    if (!links[i].collisions.empty()) drawn_links_.push_back(i);
  }
}

void WorldRecorder::start(const Scenario& scenario) {
  if (!trace_.enabled()) return;
  trace_.raw(scene_json(scenario, sim_, drawn_links_).dump());
  sample();
}

void WorldRecorder::before_tick() {
  if (!trace_.enabled()) return;
  const std::uint64_t s = structure_signature(tree_);
  if (s == tree_signature_) return;
  tree_signature_ = s;
  trace_.raw(tree_json(tree_, sim_.time()).dump());
}

void WorldRecorder::end_tick() {
  if (!trace_.enabled()) return;
  for (const std::string& place : started_drives_) {
    const planner::manipulation::Route* r = ctx_.routes().route(place);
    if (r == nullptr) continue;
    Json path = Json::array();
    for (const world::Pose2& p : r->path)
      path.push_back(Json::array({mm(p.x), mm(p.y), rounded(p.theta, 1e3)}));
    trace_.raw(Json{
        {"type", "route"}, {"t", TraceWriter::time(sim_.time())}, {"place", place}, {"path", path}}
                   .dump());
  }
  started_drives_.clear();
  const double t = sim_.time();
  // The sample index of time t: a tick at or after the due time takes the sample.
  const bool due = poses_hz_ > 0 && t * poses_hz_ + 1e-9 >= static_cast<double>(next_sample_);
  if (due || forced_) sample();
}

void WorldRecorder::finish() {
  if (trace_.enabled()) sample();
}

void WorldRecorder::on_halt(const bt::Node& node) {
  if (dynamic_cast<const bt::Action*>(&node) != nullptr) forced_ = true;
}

void WorldRecorder::on_action_start(const bt::Action& action) {
  if (!trace_.enabled()) return;
  forced_ = true;
  if (auto place = drive_place(action)) started_drives_.push_back(*place);
}

void WorldRecorder::on_action_end(const bt::Action&, bt::Status) {
  forced_ = true;
}

void WorldRecorder::sample() {
  forced_ = false;
  const double t = sim_.time();
  if (poses_hz_ > 0) {
    next_sample_ = static_cast<std::uint64_t>(std::floor(t * poses_hz_ + 1e-9)) + 1;
  }
  if (last_sample_t_ && *last_sample_t_ == t) return;
  last_sample_t_ = t;
  const world::RobotModel& robot = sim_.robot();
  Json j{{"type", "poses"}, {"t", TraceWriter::time(t)}};
  const world::Pose2 b = sim_.base_pose();
  j["base"] = Json::array({mm(b.x), mm(b.y), rounded(b.theta, 1e3)});
  Json joints = Json::array();
  for (const auto& q : sim_.joints()) {
    Json arm = Json::array();
    for (double v : q)
      arm.push_back(rounded(v, 1e3));
    joints.push_back(std::move(arm));
  }
  j["joints"] = std::move(joints);
  Json links = Json::array();
  for (std::size_t i : drawn_links_)
    links.push_back(pose7(sim_.link_pose(robot.link(i).name)));
  j["links"] = std::move(links);
  Json objects = Json::array();
  for (const std::string& name : sim_.object_names()) {
    Json row = pose7(sim_.object_pose(name));
    row.insert(row.begin(), name);
    objects.push_back(std::move(row));
  }
  j["objects"] = std::move(objects);
  Json movers = Json::array();
  for (const std::string& name : sim_.mover_names())
    movers.push_back(vec(sim_.mover_position(name)));
  j["movers"] = std::move(movers);
  Json held = Json::object();
  for (const world::ArmModel& a : robot.arms()) {
    if (auto o = sim_.held_object(a.name)) held[a.name] = *o;
  }
  j["held"] = std::move(held);
  j["battery"] = rounded(sim_.battery_level(), 1e2);
  trace_.raw(j.dump());
}

namespace {

// path_clear(place): what stands on the rest of the route, where; the same sweep the condition
// makes when it is ticked.
std::string why_path_blocked(const std::string& place,
                             planner::manipulation::ManipulationContext& ctx) {
  const auto b = ctx.routes().route_blocker(place);
  if (!b) return {};
  if (b->body.empty()) return "no route to " + place + " has been bound";
  const bool mover = b->category == world::BodyCategory::Mover;
  const Eigen::Vector3d at =
      mover ? ctx.sim().mover_position(b->body) : ctx.sim().object_pose(b->body).translation();
  char buf[160];
  std::snprintf(buf, sizeof buf,
                " at (%.3f, %.3f) is in the way: the base would touch it at (%.3f, %.3f)", at.x(),
                at.y(), b->pose.x, b->pose.y);
  return std::string(mover ? "mover " : "") + b->body + buf;
}

// reachable(arm, place): a broken arm, a place that is not there, or how far the place is
// from what the arm can reach from the base where it stands (`world::ArmModel`'s workspace
// ball); within it, what failed is IK or a collision, which only planning tells.
std::string why_out_of_reach(const std::string& arm, const std::string& place,
                             const planner::manipulation::ManipulationContext& ctx) {
  const world::Simulation& sim = ctx.sim();
  const auto a = ctx.arm_index(arm);
  if (!a) return {};
  if (sim.arm_broken(arm)) return arm + " is broken";
  const auto point = ctx.place_point(place);
  if (!point) return place + " is not in the world";
  const world::Pose2 base = sim.base_pose();
  const Eigen::Vector3d centre = sim.robot().workspace_centre(*a, base);
  const double radius = sim.robot().arm(*a).workspace_radius;
  const double d = (*point - centre).norm();
  char buf[200];
  std::snprintf(buf, sizeof buf,
                "%s at (%.3f, %.3f, %.3f) is %.2f m from %s's shoulder, %s its reach of %.2f m, "
                "from the base at (%.3f, %.3f, %.3f rad)",
                place.c_str(), point->x(), point->y(), point->z(), d, arm.c_str(),
                d > radius ? "beyond" : "within", radius, base.x, base.y, base.theta);
  std::string s = buf;
  if (d <= radius) s += "; no collision-free grasp or release was found there";
  return s;
}

}  // namespace

std::string why_false(const planner::Literal& l, const world::Simulation& sim,
                      planner::manipulation::ManipulationContext& ctx) {
  const auto& a = l.args;
  const auto held_text = [&](const std::string& arm) -> std::string {
    if (!sim.robot().find_arm(arm)) return {};
    const auto held = sim.held_object(arm);
    return held ? arm + " holds " + *held : arm + " holds nothing";
  };
  if (l.predicate == "holding" && a.size() == 2) {
    std::string s = held_text(a[0]);
    if (sim.object_exists(a[1])) {
      if (auto other = sim.holding_arm(a[1]); other && *other != a[0])
        s += "; " + *other + " holds " + a[1];
    }
    return s;
  }
  if (l.predicate == "hand_empty" && a.size() == 1) return held_text(a[0]);
  if (l.predicate == "not_held" && a.size() == 1) {
    const auto holder = sim.holding_arm(a[0]);
    return holder ? *holder + " holds " + a[0] : std::string();
  }
  if (l.predicate == "in_region" && a.size() == 2) {
    if (!sim.object_exists(a[0])) return a[0] + " is not in the world";
    std::string s = a[0] + " is at " + position_text(sim.object_pose(a[0]).translation());
    if (auto arm = sim.holding_arm(a[0])) s += ", held by " + *arm;
    return s;
  }
  if (l.predicate == "arm_ok" && a.size() == 1) {
    return sim.robot().find_arm(a[0]) && sim.arm_broken(a[0]) ? a[0] + " is broken" : "";
  }
  if (l.predicate == "absent" && a.size() == 1) {
    if (!sim.object_exists(a[0])) return {};
    std::string s = a[0] + " is at " + position_text(sim.object_pose(a[0]).translation());
    return s;
  }
  if (l.predicate == "battery_ok") {
    char buf[96];
    std::snprintf(buf, sizeof buf, "battery %.1f, low threshold %.1f", sim.battery_level(),
                  ctx.params().battery_low);
    return buf;
  }
  if (l.predicate == "path_clear" && a.size() == 1) return why_path_blocked(a[0], ctx);
  if (l.predicate == "reachable" && a.size() == 2) return why_out_of_reach(a[0], a[1], ctx);
  if (l.predicate == "robot_at") {
    const world::Pose2 b = sim.base_pose();
    char buf[96];
    std::snprintf(buf, sizeof buf, "the base is at (%.3f, %.3f, %.3f rad)", b.x, b.y, b.theta);
    return buf;
  }
  return {};
}

}  // namespace pabt::executive
