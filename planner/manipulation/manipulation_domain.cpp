#include "planner/manipulation/manipulation_domain.hpp"

#include <cmath>
#include <cstdio>
#include <memory>

#include "planner/manipulation/arm_actions.hpp"
#include "planner/manipulation/base_actions.hpp"
#include "planner/manipulation/domain_literals.hpp"
#include "planner/manipulation/make_room.hpp"

namespace pabt::planner::manipulation {

namespace {

template <class A, class... Args>
std::function<std::unique_ptr<bt::Action>()> make(Args... args) {
  return
      [args...]() mutable -> std::unique_ptr<bt::Action> { return std::make_unique<A>(args...); };
}

// ---- predicates ---------------------------------------------------------------------------

// `blocks(object, place)`: the object stands on the rest of the route to the place, or the
// robot holds it (it is on its way aside: a held object blocks nothing, but the MoveAside
// carrying it must not stop halfway).
bool blocks_route(ManipulationContext& ctx, const std::string& object, const std::string& place) {
  if (ctx.sim().holding_arm(object)) return true;
  for (const world::PathBlocker& b :
       ctx.routes().route_blockers(place, ctx.params().max_blockers_per_route)) {
    if (b.body == object) return true;
  }
  return false;
}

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
        return [&ctx, arm = l.args[0], place = l.args[1]] {
          return ctx.reach().reachable(arm, place);
        };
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
        return [&ctx, place = l.args[0]] { return !ctx.routes().route_blocker(place).has_value(); };
      };
    } else if (n == "room_for") {
      def.bind = [&ctx](const Literal& l) {
        return [&ctx, obj = l.args[0], placement = l.args[1]] {
          return room_for(ctx, obj, placement);
        };
      };
    } else if (n == "blocks") {
      def.bind = [&ctx](const Literal& l) {
        return [&ctx, obj = l.args[0], place = l.args[1]] { return blocks_route(ctx, obj, place); };
      };
    } else if (n == "battery_ok") {
      // With hysteresis, kept by the context's monitor (battery_monitor.hpp).
      def.bind = [&ctx](const Literal&) { return [&ctx] { return ctx.battery().ok(); }; };
    } else if (n == "arm_ok") {
      def.bind = [&sim](const Literal& l) {
        return [&sim, arm = l.args[0]] { return !sim.arm_broken(arm); };
      };
    } else if (n == "absent") {
      def.bind = [&sim](const Literal& l) {
        return [&sim, obj = l.args[0]] { return !sim.object_exists(obj); };
      };
    } else if (n == "not_held") {
      def.bind = [&sim](const Literal& l) {
        return [&sim, obj = l.args[0]] { return !sim.holding_arm(obj).has_value(); };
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
  return {.name = "MoveTo",
          .instantiate = [&ctx](const Literal& goal) -> Instances {
            const std::string& arm = goal.args[0];
            const std::string& place = goal.args[1];
            std::string why_not;
            const auto a = arm_of(ctx, arm, why_not);
            if (!a) return Instances::none(why_not);
            if (!ctx.binder().bind_route(*a, place, &why_not)) return Instances::none(why_not);
            const double cost = 1.0 + route_length(*ctx.routes().route(place));
            return std::vector{
                ActionInstance{.name = "MoveTo(" + arm + ", " + place + ")",
                               .template_name = "MoveTo",
                               .preconditions = {lit("path_clear", {place})},
                               .adds = {lit("reachable", {arm, place})},
                               .deletes = {lit("reachable", {"*", "*"}), lit("robot_at", {"*"})},
                               .cost = cost,
                               .make_action = make<MoveToAction>(std::ref(ctx), *a, place),
                               .args = {arm, place}}};
          },
          .doc = "Drive to a base pose from which the arm reaches the place.",
          .params = {{"arm", "arm"}, {"place", "place"}},
          .adds = {lit("reachable", {"arm", "place"})}};
}

// Two grasp families are two templates, so that one condition gets a fallback over both:
// when the top-down grasp fails, the side grasp takes over without re-planning.
ActionTemplate pick(ManipulationContext& ctx, GraspFamily family) {
  const std::string type = family == GraspFamily::Side ? "PickSide" : "Pick";
  const double base_cost = family == GraspFamily::Side ? 2.5 : 2.0;
  return {.name = type,
          .instantiate = [&ctx, family, type, base_cost](const Literal& goal) -> Instances {
            const std::string& arm = goal.args[0];
            const std::string& obj = goal.args[1];
            std::string why_not;
            const auto a = arm_of(ctx, arm, why_not);
            if (!a) return Instances::none(why_not);
            if (!ctx.sim().object_exists(obj))
              return Instances::none("'" + obj + "' is not in the world");
            std::vector<Literal> pre{lit("arm_ok", {arm}), lit("hand_empty", {arm})};
            std::vector<Literal> deletes{lit("hand_empty", {arm}), lit("in_region", {obj, "*"})};
            if (objects_pass_between_hands(ctx)) {
              pre.push_back(lit("not_held", {obj}));
              deletes.push_back(lit("not_held", {obj}));
            }
            pre.push_back(lit("reachable", {arm, obj}));
            return std::vector{
                ActionInstance{.name = type + "(" + arm + ", " + obj + ")",
                               .template_name = type,
                               .preconditions = std::move(pre),
                               .adds = {lit("holding", {arm, obj})},
                               .deletes = std::move(deletes),
                               .cost = base_cost + 0.1 * static_cast<double>(*a),
                               .make_action = make<PickAction>(std::ref(ctx), *a, obj, family),
                               .args = {arm, obj}}};
          },
          .doc = family == GraspFamily::Side ? "Grasp the object from the side."
                                             : "Grasp the object from above.",
          .params = {{"arm", "arm"}, {"object", "object"}},
          .adds = {lit("holding", {"arm", "object"})}};
}

ActionTemplate pick_top(ManipulationContext& ctx) {
  return pick(ctx, GraspFamily::TopDown);
}
ActionTemplate pick_side(ManipulationContext& ctx) {
  return pick(ctx, GraspFamily::Side);
}

ActionTemplate place(ManipulationContext& ctx) {
  return {.name = "Place",
          .instantiate = [&ctx](const Literal& goal) -> Instances {
            const std::string& obj = goal.args[0];
            const std::string& region_name = goal.args[1];
            const world::RegionSpec* region = nullptr;
            for (const auto& r : ctx.sim().spec().regions) {
              if (r.name == region_name) region = &r;
            }
            if (region == nullptr) return Instances::none("'" + region_name + "' is not a region");
            std::string why_not;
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
                return Instances::none("no collision-free placement of '" + obj + "' fits in '" +
                                       region_name + "': " + why_not + "; " + room_why_not);
              }
              Place p{PlaceKind::Placement, "", region_name, *pose, {}};
              p.room_made = make_room;
              const std::string spot = ctx.places().bind(std::move(p), region_name);
              std::vector<Literal> pre{lit("arm_ok", {arm}), lit("holding", {arm, obj}),
                                       lit("reachable", {arm, spot})};
              if (make_room) pre.insert(pre.begin(), lit("room_for", {obj, spot}));
              const Literal lands = lit("in_region", {obj, region_name});
              out.push_back({.name = "Place(" + arm + ", " + obj + ", " + spot + ")",
                             .template_name = "Place",
                             .preconditions = std::move(pre),
                             .adds = released(ctx, obj, {lands, lit("hand_empty", {arm})}),
                             .deletes = {lit("holding", {arm, obj})},
                             .cost = 2.0 + 0.1 * static_cast<double>(a),
                             .make_action = make<PlaceAction>(std::ref(ctx), a, obj, spot),
                             .args = {arm, obj, region_name}});
            }
            return out;
          },
          .doc = "Put the held object down at a free spot inside the region.",
          .params = {{"arm", "arm"}, {"object", "object"}, {"region", "region"}},
          .adds = {lit("in_region", {"object", "region"})}};
}

// What a PutDown or MoveAside keeps clear of besides the routes: the placements a MakeRoom
// empties, so that an occupant whose MakeRoom was preempted once it was lifted (room_for then
// holds) is not put back where it stood.
PutDownAction::SpotFilter away_from_emptied(const ManipulationContext& ctx) {
  return [&ctx](const Eigen::Vector2d& centre) { return clear_of_emptied_placements(ctx, centre); };
}

ActionTemplate put_down(ManipulationContext& ctx) {
  return {
      .name = "PutDown",
      .instantiate = [&ctx](const Literal& goal) -> Instances {
        const std::string& arm = goal.args[0];
        std::string why_not;
        const auto a = arm_of(ctx, arm, why_not);
        if (!a) return Instances::none(why_not);
        const auto held = ctx.sim().held_object(arm);
        if (!held) return Instances::none("'" + arm + "' holds nothing");
        return std::vector{ActionInstance{
            .name = "PutDown(" + arm + ", " + *held + ")",
            .template_name = "PutDown",
            .preconditions = {lit("holding", {arm, *held})},
            .adds = released(ctx, *held, {lit("hand_empty", {arm})}),
            .deletes = {lit("holding", {arm, *held})},
            .cost = 1.0,
            .make_action = make<PutDownAction>(std::ref(ctx), *a, *held, away_from_emptied(ctx)),
            .args = {arm, *held}}};
      },
      .doc = "Put what the arm holds down on the floor nearby, clear of the robot's routes.",
      .params = {{"arm", "arm"}, {"object", "object"}},
      .adds = {lit("hand_empty", {"arm"})}};
}

// The object or mover that blocks the route to `place` now, or a reason.
std::optional<world::PathBlocker> blocker_of(ManipulationContext& ctx, const std::string& place,
                                             std::string& why_not) {
  auto b = ctx.routes().route_blocker(place);
  if (!b) {
    why_not = "the way to '" + place + "' is clear";
  } else if (b->body.empty()) {
    why_not = "no route to '" + place + "' has been bound";
    b.reset();
  }
  return b;
}

// One way per object on the route, in the order the drive meets them: clearing the first
// does not clear the way when a second stands behind or beside it, and a way bound to an
// object that no longer blocks (`blocks` fails, it was moved) gives over to the next one
// instead of carrying that object about again.
ActionTemplate move_aside(ManipulationContext& ctx) {
  return {.name = "MoveAside",
          .instantiate = [&ctx](const Literal& goal) -> Instances {
            const std::string& place = goal.args[0];
            std::string why_not;
            if (!blocker_of(ctx, place, why_not)) return Instances::none(why_not);
            std::vector<ActionInstance> out;
            std::size_t k = 0;
            for (const world::PathBlocker& b :
                 ctx.routes().route_blockers(place, ctx.params().max_blockers_per_route)) {
              if (b.category != world::BodyCategory::Object) continue;
              for (std::size_t a = 0; a < ctx.sim().robot().arms().size(); ++a) {
                const std::string& arm = ctx.sim().robot().arm(a).name;
                const Literal cleared = lit("path_clear", {place});
                out.push_back(
                    {.name = "MoveAside(" + arm + ", " + b.body + ", " + place + ")",
                     .template_name = "MoveAside",
                     .preconditions = {lit("blocks", {b.body, place}), lit("arm_ok", {arm}),
                                       lit("holding", {arm, b.body})},
                     .adds = released(ctx, b.body, {cleared, lit("hand_empty", {arm})}),
                     .deletes = {lit("holding", {arm, b.body})},
                     .cost = 4.0 + 0.1 * static_cast<double>(a) + 0.01 * static_cast<double>(k),
                     .make_action =
                         make<PutDownAction>(std::ref(ctx), a, b.body, away_from_emptied(ctx)),
                     .args = {arm, b.body, place}});
              }
              ++k;
            }
            if (out.empty())
              return Instances::none("nothing on the route to '" + place + "' can be carried");
            return out;
          },
          .doc = "Carry an object that blocks the way to a spot clear of the routes.",
          .params = {{"arm", "arm"}, {"object", "object"}, {"place", "place"}},
          .adds = {lit("path_clear", {"place"})}};
}

ActionTemplate push_aside(ManipulationContext& ctx) {
  return {.name = "PushAside",
          .instantiate = [&ctx](const Literal& goal) -> Instances {
            const std::string& place = goal.args[0];
            std::string why_not;
            const auto b = blocker_of(ctx, place, why_not);
            if (!b) return Instances::none(why_not);
            if (b->category != world::BodyCategory::Object ||
                ctx.sim().object_spec(b->body).shape.type != world::ShapeType::Sphere) {
              return Instances::none("only a ball can be pushed out of the way ('" + b->body +
                                     "' is not one)");
            }
            // Push across the route: start beside the ball on one side, drive through it.
            const Route* route = ctx.routes().route(place);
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
              if (!ctx.checker().base_pose_free(pose, ignore)) continue;
              const std::string name = ctx.places().bind(
                  Place{PlaceKind::BasePose, "", b->body, Eigen::Isometry3d::Identity(), pose},
                  "push(" + b->body + ")", true);
              return std::vector{
                  ActionInstance{.name = "PushAside(" + b->body + ", " + place + ")",
                                 .template_name = "PushAside",
                                 .preconditions = {lit("robot_at", {name})},
                                 .adds = {lit("path_clear", {place})},
                                 .deletes = {lit("robot_at", {"*"}), lit("reachable", {"*", "*"})},
                                 .cost = 3.0,
                                 .make_action = make<PushAction>(std::ref(ctx), b->body, name),
                                 .args = {b->body, place}}};
            }
            return Instances::none("no free spot beside '" + b->body + "' to push it from");
          },
          .doc = "Push a ball that blocks the way across the route.",
          .params = {{"ball", "object"}, {"place", "place"}},
          .adds = {lit("path_clear", {"place"})}};
}

// One ledger for every wait of the run: the bound is per mover, over every route it blocks.
ActionTemplate wait_until_clear(ManipulationContext& ctx, std::shared_ptr<WaitLedger> waits) {
  return {.name = "WaitUntilClear",
          .instantiate = [&ctx, waits](const Literal& goal) -> Instances {
            const std::string& place = goal.args[0];
            std::string why_not;
            const auto b = blocker_of(ctx, place, why_not);
            if (!b) return Instances::none(why_not);
            if (b->category != world::BodyCategory::Mover)
              return Instances::none("'" + b->body + "' does not move by itself");
            if (waits->spent(b->body)) {
              char waited[32];
              std::snprintf(waited, sizeof waited, "%.1f s", waits->waited(b->body));
              return Instances::none("the mover '" + b->body + "' blocks the route to '" + place +
                                     "' and did not move on in " + waited +
                                     " of waiting for it (limits.wait_timeout)");
            }
            return std::vector{
                ActionInstance{.name = "WaitUntilClear(" + place + ")",
                               .template_name = "WaitUntilClear",
                               .adds = {lit("path_clear", {place})},
                               .cost = 5.0,
                               .make_action = make<WaitAction>(std::ref(ctx), waits, place),
                               .args = {place}}};
          },
          .doc = "Wait while a moving obstacle crosses the route.",
          .params = {{"place", "place"}},
          .adds = {lit("path_clear", {"place"})}};
}

ActionTemplate go_to(ManipulationContext& ctx) {
  return {.name = "GoTo",
          .instantiate = [&ctx](const Literal& goal) -> Instances {
            const std::string& place = goal.args[0];
            if (!ctx.is_place(place))
              return Instances::none("'" + place + "' is not a place in the world now");
            return std::vector{
                ActionInstance{.name = "GoTo(" + place + ")",
                               .template_name = "GoTo",
                               .adds = {lit("robot_at", {place})},
                               .deletes = {lit("robot_at", {"*"}), lit("reachable", {"*", "*"})},
                               .cost = 1.0,
                               .make_action = make<GoToAction>(std::ref(ctx), place),
                               .args = {place}}};
          },
          .doc = "Drive to a base pose, onto the charger, or into a region.",
          .params = {{"place", "place"}},
          .adds = {lit("robot_at", {"place"})}};
}

ActionTemplate recharge(ManipulationContext& ctx) {
  return {.name = "Recharge",
          .instantiate = [&ctx](const Literal&) -> Instances {
            if (!ctx.sim().spec().charger) return Instances::none("the world has no charger");
            const std::string charger = ctx.sim().spec().charger->name;
            return std::vector{ActionInstance{.name = "Recharge",
                                              .template_name = "Recharge",
                                              .preconditions = {lit("robot_at", {charger})},
                                              .adds = {lit("battery_ok")},
                                              .cost = 1.0,
                                              .make_action = make<RechargeAction>(std::ref(ctx))}};
          },
          .doc = "Charge at the charger until the battery is full.",
          .adds = {lit("battery_ok")}};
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
      {"blocks",
       {"object", "place"},
       "the object stands on the rest of the route to the place (or the robot holds it)"},
      {"battery_ok", {}, "the battery is above the low threshold (after a drop below it: full)"},
      {"arm_ok", {"arm"}, "the arm is not broken"},
      {"absent", {"object"}, "the object is not in the world"},
      {"not_held", {"object"}, "no gripper holds the object"},
  };
}

std::vector<std::string> manipulation_action_names() {
  return {"MoveTo",    "Pick",     "PickSide",       "Place", "PutDown", "MoveAside",
          "PushAside", "MakeRoom", "WaitUntilClear", "GoTo",  "Recharge"};
}

Domain make_manipulation_domain(ManipulationContext& ctx) {
  Domain d;
  add_predicates(d, ctx);
  for (auto make_template :
       {move_to, pick_top, pick_side, place, put_down, move_aside, push_aside, make_room_template})
    d.add_template(make_template(ctx));
  d.add_template(wait_until_clear(ctx, std::make_shared<WaitLedger>(ctx.params().wait_timeout)));
  for (auto make_template : {go_to, recharge})
    d.add_template(make_template(ctx));
  return d;
}

}  // namespace pabt::planner::manipulation
