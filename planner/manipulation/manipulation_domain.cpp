#include "planner/manipulation/manipulation_domain.hpp"

#include <cmath>
#include <memory>

#include "planner/manipulation/arm_actions.hpp"
#include "planner/manipulation/base_actions.hpp"
#include "planner/manipulation/make_room.hpp"

namespace pabt::planner::manipulation {

namespace {

Literal lit(std::string predicate, std::vector<std::string> args = {}) {
  return Literal{std::move(predicate), std::move(args)};
}

template <class A, class... Args>
std::function<std::unique_ptr<bt::Action>()> make(Args... args) {
  return
      [args...]() mutable -> std::unique_ptr<bt::Action> { return std::make_unique<A>(args...); };
}

// ---- predicates ---------------------------------------------------------------------------

void add_predicates(Domain& d, ManipulationContext& ctx) {
  world::Simulation& sim = ctx.sim();
  for (const PredicateInfo& info : manipulation_vocabulary()) {
    PredicateDef def{info.name, info.param_types, nullptr, info.doc};
    const std::string& n = info.name;
    if (n == "holding") {
      def.bind = [&sim](const Literal& l) {
        return [&sim, arm = l.args[0], obj = l.args[1]] { return sim.held_object(arm) == obj; };
      };
    } else if (n == "hand_empty") {
      def.bind = [&sim](const Literal& l) {
        return [&sim, arm = l.args[0]] { return !sim.held_object(arm).has_value(); };
      };
    } else if (n == "in_region") {
      def.bind = [&sim](const Literal& l) {
        return [&sim, obj = l.args[0], region = l.args[1]] {
          return sim.object_exists(obj) && !sim.holding_arm(obj) && sim.in_region(obj, region);
        };
      };
    } else if (n == "reachable") {
      def.bind = [&ctx](const Literal& l) {
        return [&ctx, arm = l.args[0], place = l.args[1]] { return ctx.reachable(arm, place); };
      };
    } else if (n == "robot_at") {
      def.bind = [&ctx](const Literal& l) {
        return [&ctx, place = l.args[0]] {
          world::Simulation& s = ctx.sim();
          if (const Place* p = ctx.places().find(place);
              p != nullptr && p->kind == PlaceKind::BasePose) {
            const world::Pose2 b = s.base_pose();
            return world::planar_distance(b, p->base) <= ctx.params().at_pose_distance &&
                   std::abs(world::wrap_angle(b.theta - p->base.theta)) <=
                       ctx.params().at_pose_heading;
          }
          if (s.spec().charger && s.spec().charger->name == place) return s.at_charger();
          for (const auto& r : s.spec().regions) {
            if (r.name == place) return s.robot_in_region(place);
          }
          return false;
        };
      };
    } else if (n == "path_clear") {
      def.bind = [&ctx](const Literal& l) {
        return [&ctx, place = l.args[0]] { return !ctx.route_blocker(place).has_value(); };
      };
    } else if (n == "room_for") {
      def.bind = [&ctx](const Literal& l) {
        return [&ctx, obj = l.args[0], placement = l.args[1]] {
          return room_for(ctx, obj, placement);
        };
      };
    } else if (n == "battery_ok") {
      // With hysteresis: once the level has dropped below the low threshold, the battery is
      // ok again only when it is full. Without it the recharge subtree would be dropped the
      // moment the level crossed the threshold, and the robot would shuttle to the charger.
      def.bind = [&ctx](const Literal&) {
        return [&ctx, low = std::make_shared<bool>(false)] {
          const double level = ctx.sim().battery_level();
          if (level < ctx.params().battery_low) *low = true;
          if (*low && level >= ctx.sim().spec().battery.capacity - 1e-6) *low = false;
          return !*low;
        };
      };
    } else if (n == "arm_ok") {
      def.bind = [&sim](const Literal& l) {
        return [&sim, arm = l.args[0]] { return !sim.arm_broken(arm); };
      };
    } else if (n == "absent") {
      def.bind = [&sim](const Literal& l) {
        return [&sim, obj = l.args[0]] { return !sim.object_exists(obj); };
      };
    }
    d.add_predicate(std::move(def));
  }
}

// ---- templates ----------------------------------------------------------------------------

std::optional<std::size_t> arm_of(ManipulationContext& ctx, const std::string& arm,
                                  std::string& why_not) {
  const auto a = ctx.arm_index(arm);
  if (!a) why_not = "the robot has no arm '" + arm + "'";
  return a;
}

double route_length(const Route& r) {
  double len = 0.0;
  for (std::size_t i = 0; i + 1 < r.path.size(); ++i)
    len += world::planar_distance(r.path[i], r.path[i + 1]);
  return len;
}

ActionTemplate move_to(ManipulationContext& ctx) {
  return {"MoveTo",
          {"reachable"},
          [&ctx](const Literal& goal, std::string& why_not) -> std::vector<ActionInstance> {
            const std::string& arm = goal.args[0];
            const std::string& place = goal.args[1];
            const auto a = arm_of(ctx, arm, why_not);
            if (!a) return {};
            if (!ctx.bind_route(*a, place, &why_not)) return {};
            const double cost = 1.0 + route_length(*ctx.route(place));
            return {{"MoveTo(" + arm + ", " + place + ")",
                     "MoveTo",
                     {lit("path_clear", {place})},
                     {lit("reachable", {arm, place})},
                     {lit("reachable", {"*", "*"}), lit("robot_at", {"*"})},
                     cost,
                     make<MoveToAction>(std::ref(ctx), *a, place),
                     {arm, place}}};
          },
          "Drive to a base pose from which the arm reaches the place.",
          {{"arm", "arm"}, {"place", "place"}},
          lit("reachable", {"arm", "place"})};
}

// Two grasp families are two templates, so that one condition gets a fallback over both:
// when the top-down grasp fails, the side grasp takes over without re-planning.
ActionTemplate pick(ManipulationContext& ctx, GraspFamily family) {
  const std::string type = family == GraspFamily::Side ? "PickSide" : "Pick";
  const double base_cost = family == GraspFamily::Side ? 2.5 : 2.0;
  return {type,
          {"holding"},
          [&ctx, family, type, base_cost](const Literal& goal,
                                          std::string& why_not) -> std::vector<ActionInstance> {
            const std::string& arm = goal.args[0];
            const std::string& obj = goal.args[1];
            const auto a = arm_of(ctx, arm, why_not);
            if (!a) return {};
            if (!ctx.sim().object_exists(obj)) {
              why_not = "'" + obj + "' is not in the world";
              return {};
            }
            return {{type + "(" + arm + ", " + obj + ")",
                     type,
                     {lit("arm_ok", {arm}), lit("hand_empty", {arm}), lit("reachable", {arm, obj})},
                     {lit("holding", {arm, obj})},
                     {lit("hand_empty", {arm}), lit("in_region", {obj, "*"})},
                     base_cost + 0.1 * static_cast<double>(*a),
                     make<PickAction>(std::ref(ctx), *a, obj, family),
                     {arm, obj}}};
          },
          family == GraspFamily::Side ? "Grasp the object from the side."
                                      : "Grasp the object from above.",
          {{"arm", "arm"}, {"object", "object"}},
          lit("holding", {"arm", "object"})};
}

ActionTemplate pick_top(ManipulationContext& ctx) {
  return pick(ctx, GraspFamily::TopDown);
}
ActionTemplate pick_side(ManipulationContext& ctx) {
  return pick(ctx, GraspFamily::Side);
}

ActionTemplate place(ManipulationContext& ctx) {
  return {"Place",
          {"in_region"},
          [&ctx](const Literal& goal, std::string& why_not) -> std::vector<ActionInstance> {
            const std::string& obj = goal.args[0];
            const std::string& region_name = goal.args[1];
            const world::RegionSpec* region = nullptr;
            for (const auto& r : ctx.sim().spec().regions) {
              if (r.name == region_name) region = &r;
            }
            if (region == nullptr) {
              why_not = "'" + region_name + "' is not a region";
              return {};
            }
            std::vector<ActionInstance> out;
            for (std::size_t a = 0; a < ctx.sim().robot().arms().size(); ++a) {
              const std::string& arm = ctx.sim().robot().arm(a).name;
              auto pose = sample_free_placement(ctx, obj, *region, &why_not);
              // Where only objects leave no room, the placement is bound where the object
              // fits once they are gone, and `room_for` (achieved by MakeRoom) comes first: the
              // occupants are carried off before the object is picked, while the hand is free.
              const bool make_room = !pose;
              std::string room_why_not;
              if (make_room) pose = sample_placement_making_room(ctx, obj, *region, &room_why_not);
              if (!pose) {
                why_not = "no collision-free placement of '" + obj + "' fits in '" + region_name +
                          "': " + why_not + "; " + room_why_not;
                return {};
              }
              Place p{PlaceKind::Placement, "", region_name, *pose, {}};
              p.room_made = make_room;
              const std::string spot = ctx.places().bind(std::move(p), region_name);
              std::vector<Literal> pre{lit("arm_ok", {arm}), lit("holding", {arm, obj}),
                                       lit("reachable", {arm, spot})};
              if (make_room) pre.insert(pre.begin(), lit("room_for", {obj, spot}));
              out.push_back({"Place(" + arm + ", " + obj + ", " + spot + ")",
                             "Place",
                             std::move(pre),
                             {lit("in_region", {obj, region_name}), lit("hand_empty", {arm})},
                             {lit("holding", {arm, obj})},
                             2.0 + 0.1 * static_cast<double>(a),
                             make<PlaceAction>(std::ref(ctx), a, obj, spot),
                             {arm, obj, region_name}});
            }
            return out;
          },
          "Put the held object down at a free spot inside the region.",
          {{"arm", "arm"}, {"object", "object"}, {"region", "region"}},
          lit("in_region", {"object", "region"})};
}

// What a PutDown or MoveAside keeps clear of besides the routes: the placements a MakeRoom
// empties, so that an occupant whose MakeRoom was preempted once it was lifted (room_for then
// holds) is not put back where it stood.
PutDownAction::SpotFilter away_from_emptied(const ManipulationContext& ctx) {
  return [&ctx](const Eigen::Vector2d& centre) { return clear_of_emptied_placements(ctx, centre); };
}

ActionTemplate put_down(ManipulationContext& ctx) {
  return {"PutDown",
          {"hand_empty"},
          [&ctx](const Literal& goal, std::string& why_not) -> std::vector<ActionInstance> {
            const std::string& arm = goal.args[0];
            const auto a = arm_of(ctx, arm, why_not);
            if (!a) return {};
            const auto held = ctx.sim().held_object(arm);
            if (!held) {
              why_not = "'" + arm + "' holds nothing";
              return {};
            }
            return {{"PutDown(" + arm + ", " + *held + ")",
                     "PutDown",
                     {lit("holding", {arm, *held})},
                     {lit("hand_empty", {arm})},
                     {lit("holding", {arm, *held})},
                     1.0,
                     make<PutDownAction>(std::ref(ctx), *a, *held, away_from_emptied(ctx)),
                     {arm, *held}}};
          },
          "Put what the arm holds down on the floor nearby, clear of the robot's routes.",
          {{"arm", "arm"}, {"object", "object"}},
          lit("hand_empty", {"arm"})};
}

// The object or mover that blocks the route to `place` now, or a reason.
std::optional<world::PathBlocker> blocker_of(ManipulationContext& ctx, const std::string& place,
                                             std::string& why_not) {
  auto b = ctx.route_blocker(place);
  if (!b) {
    why_not = "the way to '" + place + "' is clear";
  } else if (b->body.empty()) {
    why_not = "no route to '" + place + "' has been bound";
    b.reset();
  }
  return b;
}

ActionTemplate move_aside(ManipulationContext& ctx) {
  return {"MoveAside",
          {"path_clear"},
          [&ctx](const Literal& goal, std::string& why_not) -> std::vector<ActionInstance> {
            const std::string& place = goal.args[0];
            const auto b = blocker_of(ctx, place, why_not);
            if (!b) return {};
            if (b->category != world::BodyCategory::Object) {
              why_not = "'" + b->body + "' cannot be carried";
              return {};
            }
            std::vector<ActionInstance> out;
            for (std::size_t a = 0; a < ctx.sim().robot().arms().size(); ++a) {
              const std::string& arm = ctx.sim().robot().arm(a).name;
              out.push_back({"MoveAside(" + arm + ", " + b->body + ", " + place + ")",
                             "MoveAside",
                             {lit("arm_ok", {arm}), lit("holding", {arm, b->body})},
                             {lit("path_clear", {place}), lit("hand_empty", {arm})},
                             {lit("holding", {arm, b->body})},
                             4.0 + 0.1 * static_cast<double>(a),
                             make<PutDownAction>(std::ref(ctx), a, b->body, away_from_emptied(ctx)),
                             {arm, b->body, place}});
            }
            return out;
          },
          "Carry the object that blocks the way to a spot clear of the routes.",
          {{"arm", "arm"}, {"object", "object"}, {"place", "place"}},
          lit("path_clear", {"place"})};
}

ActionTemplate push_aside(ManipulationContext& ctx) {
  return {"PushAside",
          {"path_clear"},
          [&ctx](const Literal& goal, std::string& why_not) -> std::vector<ActionInstance> {
            const std::string& place = goal.args[0];
            const auto b = blocker_of(ctx, place, why_not);
            if (!b) return {};
            if (b->category != world::BodyCategory::Object ||
                ctx.sim().object_spec(b->body).shape.type != world::ShapeType::Sphere) {
              why_not = "only a ball can be pushed out of the way ('" + b->body + "' is not one)";
              return {};
            }
            // Push across the route: start beside the ball on one side, drive through it.
            const Route* route = ctx.route(place);
            const std::size_t seg = std::min(b->segment, route->path.size() - 2);
            const Eigen::Vector2d along =
                (route->path[seg + 1].position() - route->path[seg].position()).normalized();
            const Eigen::Vector3d ball = ctx.sim().object_pose(b->body).translation();
            const double r = ctx.sim().object_spec(b->body).shape.radius;
            const double back = 0.35 + r + ctx.params().push_standoff;
            for (const double side : {1.0, -1.0}) {
              const Eigen::Vector2d push_dir = side * Eigen::Vector2d(-along.y(), along.x());
              const Eigen::Vector2d start = ball.head<2>() - back * push_dir;
              const world::Pose2 pose{start.x(), start.y(), std::atan2(push_dir.y(), push_dir.x())};
              world::IgnoreSet ignore{b->body};
              ignore.add(world::BodyCategory::Mover);
              if (!ctx.base_pose_free(pose, ignore)) continue;
              const std::string name = ctx.places().bind(
                  Place{PlaceKind::BasePose, "", b->body, Eigen::Isometry3d::Identity(), pose},
                  "push(" + b->body + ")", true);
              return {{"PushAside(" + b->body + ", " + place + ")",
                       "PushAside",
                       {lit("robot_at", {name})},
                       {lit("path_clear", {place})},
                       {lit("robot_at", {"*"}), lit("reachable", {"*", "*"})},
                       3.0,
                       make<PushAction>(std::ref(ctx), b->body, name),
                       {b->body, place}}};
            }
            why_not = "no free spot beside '" + b->body + "' to push it from";
            return {};
          },
          "Push a ball that blocks the way across the route.",
          {{"ball", "object"}, {"place", "place"}},
          lit("path_clear", {"place"})};
}

ActionTemplate wait_until_clear(ManipulationContext& ctx) {
  return {"WaitUntilClear",
          {"path_clear"},
          [&ctx](const Literal& goal, std::string& why_not) -> std::vector<ActionInstance> {
            const std::string& place = goal.args[0];
            const auto b = blocker_of(ctx, place, why_not);
            if (!b) return {};
            if (b->category != world::BodyCategory::Mover) {
              why_not = "'" + b->body + "' does not move by itself";
              return {};
            }
            return {{"WaitUntilClear(" + place + ")",
                     "WaitUntilClear",
                     {},
                     {lit("path_clear", {place})},
                     {},
                     5.0,
                     make<WaitAction>(std::ref(ctx), place),
                     {place}}};
          },
          "Wait while a moving obstacle crosses the route.",
          {{"place", "place"}},
          lit("path_clear", {"place"})};
}

ActionTemplate go_to(ManipulationContext& ctx) {
  return {"GoTo",
          {"robot_at"},
          [&ctx](const Literal& goal, std::string& why_not) -> std::vector<ActionInstance> {
            const std::string& place = goal.args[0];
            if (!ctx.is_place(place)) {
              why_not = "'" + place + "' is not a place in the world now";
              return {};
            }
            return {{"GoTo(" + place + ")",
                     "GoTo",
                     {},
                     {lit("robot_at", {place})},
                     {lit("robot_at", {"*"}), lit("reachable", {"*", "*"})},
                     1.0,
                     make<GoToAction>(std::ref(ctx), place),
                     {place}}};
          },
          "Drive to a base pose, onto the charger, or into a region.",
          {{"place", "place"}},
          lit("robot_at", {"place"})};
}

ActionTemplate recharge(ManipulationContext& ctx) {
  return {"Recharge",
          {"battery_ok"},
          [&ctx](const Literal&, std::string& why_not) -> std::vector<ActionInstance> {
            if (!ctx.sim().spec().charger) {
              why_not = "the world has no charger";
              return {};
            }
            const std::string charger = ctx.sim().spec().charger->name;
            return {{"Recharge",
                     "Recharge",
                     {lit("robot_at", {charger})},
                     {lit("battery_ok")},
                     {},
                     1.0,
                     make<RechargeAction>(std::ref(ctx)),
                     {}}};
          },
          "Charge at the charger until the battery is full.",
          {},
          lit("battery_ok")};
}

}  // namespace

std::vector<PredicateInfo> manipulation_vocabulary() {
  return {
      {"holding", {"arm", "object"}, "the arm's gripper holds the object"},
      {"hand_empty", {"arm"}, "the arm's gripper holds nothing"},
      {"in_region", {"object", "region"}, "the object rests with its centre in the region"},
      {"reachable", {"arm", "place"}, "the arm reaches the place from where the base is"},
      {"robot_at", {"place"}, "the base is at the place (a bound pose, the charger, a region)"},
      {"path_clear", {"place"}, "nothing movable stands on the rest of the route to the place"},
      {"room_for",
       {"object", "place"},
       "no other object rests where the object goes at the bound placement"},
      {"battery_ok", {}, "the battery is above the low threshold (after a drop below it: full)"},
      {"arm_ok", {"arm"}, "the arm is not broken"},
      {"absent", {"object"}, "the object is not in the world"},
  };
}

std::vector<std::string> manipulation_action_names() {
  return {"MoveTo",    "Pick",     "PickSide",       "Place", "PutDown", "MoveAside",
          "PushAside", "MakeRoom", "WaitUntilClear", "GoTo",  "Recharge"};
}

Domain make_manipulation_domain(ManipulationContext& ctx) {
  Domain d;
  add_predicates(d, ctx);
  for (auto make_template : {move_to, pick_top, pick_side, place, put_down, move_aside, push_aside,
                             make_room_template, wait_until_clear, go_to, recharge}) {
    d.add_template(make_template(ctx));
  }
  return d;
}

}  // namespace pabt::planner::manipulation
