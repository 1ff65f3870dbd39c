#include "planner/manipulation/arm_actions.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <memory>
#include <random>

#include "planner/manipulation/arm_steps.hpp"
#include "planner/manipulation/base_actions.hpp"
#include "planner/manipulation/route_clearance.hpp"
#include "planner/sampling/placement_sampler.hpp"
#include "world/names.hpp"

namespace pabt::planner::manipulation {

namespace {

using StepResult = WorldAction::StepResult;

// The steps after a release plan is known: approach, descend, open, check, retreat, tuck.
void append_release(std::vector<WorldAction::Step>& steps, ManipulationContext& ctx,
                    std::size_t arm, const std::shared_ptr<std::optional<ReachPlan>>& plan,
                    const std::string& object) {
  const std::string arm_name = ctx.sim().robot().arm(arm).name;
  steps.push_back(arm_steps::move_to(ctx, arm, [plan] { return (*plan)->q_approach; }, {}));
  steps.push_back(arm_steps::move_to(
      ctx, arm, [plan] { return (*plan)->q_target; }, world::IgnoreSet{world::kFloorName}));
  steps.push_back(arm_steps::open_gripper(ctx, arm));
  steps.push_back([&ctx, arm_name, object] {
    return ctx.sim().held_object(arm_name) ? StepResult::fail("'" + object + "' was not released")
                                           : StepResult::done();
  });
  steps.push_back(arm_steps::move_to(
      ctx, arm, [plan] { return (*plan)->q_retreat; }, world::IgnoreSet{object}));
  steps.push_back(arm_steps::tuck(ctx, arm));
}

// The release plan for putting the held object's centre at `centre`, from where the base is.
WorldAction::Step plan_release_at(ManipulationContext& ctx, std::size_t arm,
                                  std::shared_ptr<std::optional<ReachPlan>> plan,
                                  std::string object,
                                  std::function<std::optional<Eigen::Vector3d>()> centre) {
  return [&ctx, arm, plan, object, centre] {
    const std::string& arm_name = ctx.sim().robot().arm(arm).name;
    if (ctx.sim().held_object(arm_name) != object) {
      return StepResult::fail("'" + arm_name + "' does not hold '" + object + "'");
    }
    const auto c = centre();
    if (!c) return StepResult::fail("no free spot to put '" + object + "' down within reach");
    *plan = ctx.reach().plan_release(arm, *c, ctx.sim().base_pose());
    return *plan ? StepResult::done()
                 : StepResult::fail("cannot reach the placement of '" + object + "' from here");
  };
}

}  // namespace

std::vector<WorldAction::Step> PickAction::script() {
  auto plan = std::make_shared<std::optional<ReachPlan>>();
  const std::string arm_name = ctx_.sim().robot().arm(arm_).name;
  std::vector<Step> steps{arm_steps::lift_clear(ctx_, arm_)};
  steps.push_back([this, plan, arm_name] {
    if (!ctx_.sim().object_exists(object_)) return StepResult::fail("'" + object_ + "' is gone");
    if (const auto held = ctx_.sim().held_object(arm_name); held) {
      return *held == object_ ? StepResult::done()
                              : StepResult::fail("'" + arm_name + "' holds '" + *held + "'");
    }
    // The planner's `not_held` keeps such a grasp out of its plans; an action from a
    // hand-written tree is refused here rather than closing two grippers on one object.
    if (const auto holder = ctx_.sim().holding_arm(object_); holder) {
      return StepResult::fail("'" + *holder + "' holds '" + object_ + "'");
    }
    *plan = ctx_.reach().plan_grasp(arm_, object_, ctx_.sim().base_pose(), family_, skip_);
    if (!*plan && skip_ > 0)
      *plan = ctx_.reach().plan_grasp(arm_, object_, ctx_.sim().base_pose(), family_);
    return *plan ? StepResult::done()
                 : StepResult::fail("no reachable grasp of '" + object_ + "' from here");
  });
  steps.push_back(arm_steps::open_gripper(ctx_, arm_));
  steps.push_back(arm_steps::move_to(
      ctx_, arm_, [plan] { return (*plan)->q_approach; }, world::IgnoreSet{object_}));
  steps.push_back(arm_steps::move_to(
      ctx_, arm_, [plan] { return (*plan)->q_target; },
      world::IgnoreSet{object_, world::kFloorName}));
  steps.push_back(arm_steps::close_gripper(ctx_, arm_));
  steps.push_back([this, arm_name] {
    return ctx_.sim().held_object(arm_name) == object_
               ? StepResult::done()
               : StepResult::fail("the grasp missed '" + object_ + "'");
  });
  steps.push_back(arm_steps::move_to(
      ctx_, arm_, [plan] { return (*plan)->q_retreat; }, world::IgnoreSet{world::kFloorName}));
  steps.push_back(arm_steps::tuck(ctx_, arm_));
  return steps;
}

std::optional<Eigen::Isometry3d> sample_free_placement(ManipulationContext& ctx,
                                                       const std::string& object,
                                                       const world::RegionSpec& region,
                                                       std::string* why_not) {
  if (!ctx.sim().object_exists(object)) {
    if (why_not != nullptr) *why_not = "'" + object + "' does not exist";
    return std::nullopt;
  }
  const world::CollisionScene& scene = ctx.sim().collision_scene();
  world::IgnoreSet ignore{object};
  ignore.add(world::BodyCategory::Robot);
  const PlacementValidity free = [&](const world::Shape& shape, const Eigen::Isometry3d& pose) {
    return scene.shape_free(shape, pose, ignore);
  };
  PlacementOptions options;
  options.max_tries = static_cast<std::size_t>(ctx.params().placement_tries);
  auto samples =
      sample_placement(ctx.sim().object_spec(object).shape, region, free, ctx.rng(), options);
  if (!samples.found() && !ctx.sim().mover_names().empty()) {
    // A spot clear of the movers is best; with none (a cart parked over the whole region), a
    // spot under one: movers leave, and `path_clear` of the placement waits for it to.
    ignore.add(world::BodyCategory::Mover);
    samples =
        sample_placement(ctx.sim().object_spec(object).shape, region, free, ctx.rng(), options);
  }
  if (!samples.found()) {
    if (why_not != nullptr) *why_not = samples.failure_reason;
    return std::nullopt;
  }
  return samples.best();
}

bool PlaceAction::resample() {
  Place* p = ctx_.places().find(placement_);
  if (p == nullptr) return false;
  const world::RegionSpec& region = ctx_.sim().region(p->entity);
  const auto pose = sample_free_placement(ctx_, object_, region);
  if (!pose) return false;
  p->pose = *pose;
  return true;
}

void PickAction::on_attempt_failed() {
  ctx_.reach().note_failed_reach(ctx_.sim().robot().arm(arm_).name, object_);
}

void PlaceAction::on_attempt_failed() {
  ctx_.reach().note_failed_reach(ctx_.sim().robot().arm(arm_).name, placement_);
}

bool PlaceAction::samples_decide(const Literal& literal) const {
  return std::find(literal.args.begin(), literal.args.end(), placement_) != literal.args.end();
}

std::vector<WorldAction::Step> PlaceAction::script() {
  auto plan = std::make_shared<std::optional<ReachPlan>>();
  std::vector<Step> steps{arm_steps::lift_clear(ctx_, arm_)};
  steps.push_back(
      plan_release_at(ctx_, arm_, plan, object_, [this]() -> std::optional<Eigen::Vector3d> {
        const Place* p = ctx_.places().find(placement_);
        if (p == nullptr) return std::nullopt;
        return p->pose.translation();
      }));
  append_release(steps, ctx_, arm_, plan, object_);
  return steps;
}

std::optional<Eigen::Vector3d> PutDownAction::free_spot(const world::Pose2& base) {
  // The floor all around the robot, off its base and clear of its routes: the arm turns, and
  // IK decides what it reaches.
  const double reach = ctx_.params().put_down_reach;
  world::RegionSpec patch{
      "put-down", {base.x - reach, base.y - reach, 0.0}, {base.x + reach, base.y + reach, 0.5}};
  const world::CollisionScene& scene = ctx_.sim().collision_scene();
  world::IgnoreSet ignore{object_};
  ignore.add(world::BodyCategory::Robot);
  // Far enough from every route that no pose the robot resumes one from sweeps the object
  // (route_clearance.hpp): a blocker carried aside must not be in the way again.
  const double clearance = std::max(
      ctx_.params().put_down_clearance,
      route_clearance(footprint_radius(ctx_.sim().robot(), ctx_.checker().travel_configuration()),
                      ctx_.sim().object_spec(object_).shape, ctx_.params().route_reuse_distance));
  const PlacementValidity ok = [&](const world::Shape& shape, const Eigen::Isometry3d& pose) {
    const Eigen::Vector2d at = pose.translation().head<2>();
    return (at - base.position()).norm() >= 0.4 &&
           ctx_.routes().distance_to_routes(at) >= clearance && (!also_clear_ || also_clear_(at)) &&
           scene.shape_free(shape, pose, ignore) &&
           ctx_.reach().plan_release(arm_, pose.translation(), base).has_value();
  };
  PlacementOptions options;
  options.support_height = 0.0;
  options.max_tries = 200;
  const auto samples =
      sample_placement(ctx_.sim().object_spec(object_).shape, patch, ok, ctx_.rng(), options);
  if (!samples.found()) return std::nullopt;
  return samples.best().translation();
}

std::optional<Route> PutDownAction::detour_to_a_free_spot() {
  // Base poses on rings around the robot, nearest first, each free (arms tucked), with a free
  // spot from there and a route to it. Few tries: each costs a placement search. The far ring
  // is tried only when the near one offers nothing (a corner of the floor whose near spots the
  // bound routes all keep clear): a longer drive is better than giving up the object, which
  // nothing else in the tree can put down.
  const int tries = ctx_.params().put_down_detour_tries;
  struct Ring {
    double min_step, max_step;  // metres
  };
  const std::array<Ring, 2> rings{
      Ring{ctx_.params().put_down_detour_min_step, ctx_.params().put_down_detour_max_step},
      Ring{ctx_.params().put_down_detour_max_step, ctx_.params().put_down_detour_far_step}};
  const world::Pose2 here = ctx_.sim().base_pose();
  world::IgnoreSet movers;
  movers.add(world::BodyCategory::Mover);
  // Once, not per try: the robot does not move while it looks, and with a broken arm the
  // travel configuration costs self-collision tests to find.
  const world::ArmJoints tucked = ctx_.checker().travel_configuration();
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  for (const Ring& ring : rings) {
    for (int i = 0; i < tries; ++i) {
      const double step = ring.min_step + (ring.max_step - ring.min_step) * i / (tries - 1);
      const double bearing = 2.0 * M_PI * unit(ctx_.rng());
      const world::Pose2 pose{here.x + step * std::cos(bearing), here.y + step * std::sin(bearing),
                              here.theta};
      if (!ctx_.checker().robot_free(pose, tucked, movers)) continue;
      if (!free_spot(pose)) continue;
      if (auto route = ctx_.routes().plan_route(pose, {})) return route;
    }
  }
  return std::nullopt;
}

std::vector<WorldAction::Step> PutDownAction::script() {
  auto plan = std::make_shared<std::optional<ReachPlan>>();
  auto detour = std::make_shared<std::optional<Route>>();
  std::vector<Step> steps{arm_steps::lift_clear(ctx_, arm_)};
  steps.push_back([this, detour] {
    detour->reset();
    const std::string none =
        "no free spot to put '" + object_ + "' down within reach, here or within a 4 m drive";
    if (ctx_.reach().put_down_refuted_here(object_))
      return StepResult::fail(none + " (searched before)");
    if (free_spot(ctx_.sim().base_pose())) return StepResult::done();
    *detour = detour_to_a_free_spot();
    if (detour->has_value()) return StepResult::done();
    ctx_.reach().note_failed_put_down(object_);
    return StepResult::fail(none);
  });
  // The drive's route was planned with every arm tucked: tuck them all, not only this one.
  std::vector<Step> tucks;
  append_tuck(tucks, ctx_);
  for (Step& tuck : tucks) {
    steps.push_back([tuck = std::move(tuck), detour] {
      return detour->has_value() ? tuck() : StepResult::done();
    });
  }
  steps.push_back([this, detour] {
    return detour->has_value() ? drive(ctx_, (*detour)->path) : StepResult::done();
  });
  steps.push_back(plan_release_at(ctx_, arm_, plan, object_,
                                  [this] { return free_spot(ctx_.sim().base_pose()); }));
  append_release(steps, ctx_, arm_, plan, object_);
  return steps;
}

}  // namespace pabt::planner::manipulation
