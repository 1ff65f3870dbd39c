#include "planner/manipulation/base_actions.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>

#include "planner/manipulation/arm_steps.hpp"
#include "planner/manipulation/back_off.hpp"

namespace pabt::planner::manipulation {

namespace {

using StepResult = WorldAction::StepResult;

world::BaseLimits limits(const ManipulationContext& ctx) {
  return {ctx.params().base_speed, ctx.params().base_turn_rate};
}

bool at_travel(ManipulationContext& ctx, std::size_t arm) {
  const std::vector<double>& q = ctx.sim().joint_positions(ctx.sim().robot().arm(arm).name);
  const std::vector<double> travel = ctx.checker().travel_configuration()[arm];
  for (std::size_t i = 0; i < q.size(); ++i) {
    if (std::abs(q[i] - travel[i]) > 1e-3) return false;
  }
  return true;
}

}  // namespace

// Arms that are out go first: an action halted at its grasp leaves that gripper on the floor,
// and while it is there a motion of another arm, checked against the whole robot, cannot be
// planned.
void append_tuck(std::vector<WorldAction::Step>& steps, ManipulationContext& ctx) {
  std::vector<std::size_t> arms;
  for (std::size_t a = 0; a < ctx.sim().robot().arms().size(); ++a) {
    if (!ctx.sim().arm_broken(ctx.sim().robot().arm(a).name)) arms.push_back(a);
  }
  std::stable_partition(arms.begin(), arms.end(),
                        [&](std::size_t a) { return !at_travel(ctx, a); });
  for (std::size_t a : arms) {
    steps.push_back(arm_steps::lift_clear(ctx, a));
    steps.push_back(back_off_for_tuck(ctx, a));
    steps.push_back(arm_steps::tuck(ctx, a));
  }
}

WorldAction::StepResult drive(ManipulationContext& ctx, std::vector<world::Pose2> path) {
  if (path.size() >= 2) path.erase(path.begin());
  if (path.empty()) return StepResult::done();
  return StepResult::issued(ctx.sim().follow_base_path(std::move(path), limits(ctx)));
}

bool MoveToAction::resample() {
  return ctx_.binder().bind_route(arm_, place_);
}

std::optional<std::vector<world::Pose2>> MoveToAction::way_from_here(std::string& why) {
  const Route* route = ctx_.routes().route(place_);
  const auto point = ctx_.place_point(place_);
  if (route != nullptr && point && (*point - route->target).norm() > Route::kTargetMoved) {
    // the target moved: bind a goal near where it is now
    if (!ctx_.binder().bind_route(arm_, place_, &why)) return std::nullopt;
    route = ctx_.routes().route(place_);
  } else if (route != nullptr && ctx_.binder().rebind_route_over_release(arm_, place_)) {
    route = ctx_.routes().route(place_);
  }
  if (route == nullptr) {
    why = "no route to '" + place_ + "' was bound";
    return std::nullopt;
  }
  std::vector<world::Pose2> rest = ctx_.routes().remaining_route(*route);
  // Re-plan to the same goal when the robot wandered off the route, and when the way back
  // onto it runs into furniture: from a pose beside a doorway, turned away from it, the
  // straight join to the next waypoint swept the doorway's wall (blocking_cube, seed 27
  // with base poses drawn on the robot's side first), and the robot stood stuck against it.
  const world::IgnoreSet place_bodies = ctx_.place_bodies(place_);
  if (rest.empty() || ctx_.routes().furniture_in_the_way(rest, place_bodies)) {
    auto fresh = ctx_.routes().plan_route(route->goal, place_bodies);
    if (!fresh) {
      why = "no route to '" + place_ + "' from here";
      return std::nullopt;
    }
    rest = fresh->path;
    ctx_.routes().set_route(place_, std::move(*fresh));
  }
  return rest;
}

std::vector<WorldAction::Step> MoveToAction::script() {
  std::vector<Step> steps;
  append_tuck(steps, ctx_);
  // The way is found once per attempt; when the base must first move off a contact (a wall's
  // end the last drive stopped against), it is found again from there.
  auto way = std::make_shared<std::optional<std::vector<world::Pose2>>>();
  steps.push_back([this, way] {
    std::string why;
    auto rest = way_from_here(why);
    if (!rest) return StepResult::fail(why);
    if (const auto away = unstick_pose(ctx_, *rest)) {
      way->reset();
      return drive(ctx_, {rest->front(), *away});
    }
    *way = std::move(*rest);
    return StepResult::done();
  });
  steps.push_back([this, way] {
    if (!way->has_value()) {
      std::string why;
      *way = way_from_here(why);
      if (!way->has_value()) return StepResult::fail(why);
    }
    return drive(ctx_, std::move(**way));
  });
  steps.push_back([this] {
    const std::string& arm = ctx_.sim().robot().arm(arm_).name;
    return ctx_.reach().reachable(arm, place_)
               ? StepResult::done()
               : StepResult::fail("arrived, but '" + arm + "' does not reach '" + place_ + "'");
  });
  return steps;
}

std::vector<WorldAction::Step> GoToAction::script() {
  std::vector<Step> steps;
  append_tuck(steps, ctx_);
  steps.push_back([this] {
    world::Pose2 goal = ctx_.sim().base_pose();
    if (const Place* p = ctx_.places().find(place_);
        p != nullptr && p->kind == PlaceKind::BasePose) {
      goal = p->base;
    } else if (const auto point = ctx_.place_point(place_)) {
      goal.x = point->x();
      goal.y = point->y();
    } else {
      return StepResult::fail("unknown place '" + place_ + "'");
    }
    auto route = ctx_.routes().plan_route(goal, ctx_.place_bodies(place_));
    if (!route) return StepResult::fail("no route to '" + place_ + "'");
    return drive(ctx_, route->path);
  });
  return steps;
}

std::vector<WorldAction::Step> PushAction::script() {
  std::vector<Step> steps;
  append_tuck(steps, ctx_);
  steps.push_back([this] {
    const world::Pose2 here = ctx_.sim().base_pose();
    const double d = ctx_.params().push_distance;
    const world::Pose2 through{here.x + d * std::cos(here.theta), here.y + d * std::sin(here.theta),
                               here.theta};
    return drive(ctx_, {here, through});
  });
  return steps;
}

std::vector<WorldAction::Step> RechargeAction::script() {
  return {[this] { return StepResult::issued(ctx_.sim().charge()); }};
}

bool WaitAction::blocked_by_a_mover_or_nothing() {
  const auto blocker = ctx_.routes().route_blocker(place_);
  blocked_ = blocker.has_value();
  if (!blocked_ && !blocker_.empty()) waits_->cleared(blocker_);  // it moved on
  if (blocker && !blocker->body.empty()) blocker_ = blocker->body;
  return !blocker || blocker->category == world::BodyCategory::Mover;
}

std::optional<bt::Status> WaitAction::give_up_if_spent() {
  if (!blocked_ || !waits_->spent(blocker_)) return std::nullopt;
  char waited[32];
  std::snprintf(waited, sizeof waited, "%.1f s", waits_->waited(blocker_));
  failure_ = "the route to '" + place_ + "' is still blocked by '" + blocker_ + "' after " +
             waited + " of waiting for it (limits.wait_timeout)";
  gave_up_ = true;
  return bt::Status::Failure;
}

bt::Status WaitAction::on_start() {
  last_ = ctx_.sim().time();
  gave_up_ = false;
  if (!blocked_by_a_mover_or_nothing()) {
    failure_ = "the route to '" + place_ + "' is blocked by '" + blocker_ + "', not by a mover";
    return bt::Status::Failure;
  }
  if (auto spent = give_up_if_spent()) return *spent;
  return bt::Status::Running;
}

bt::Status WaitAction::on_running() {
  const double now = ctx_.sim().time();
  if (!blocked_by_a_mover_or_nothing()) {
    failure_ = "the route to '" + place_ + "' is blocked by '" + blocker_ + "', not by a mover";
    return bt::Status::Failure;
  }
  if (blocked_) waits_->charge(blocker_, now - last_);
  last_ = now;
  if (auto spent = give_up_if_spent()) return *spent;
  return bt::Status::Running;
}

void WaitAction::on_halted() {
  // Halted because the route is clear (the usual end of a wait): the mover has moved on, and
  // the next wait for it starts afresh. Halted for another reason, the time waited stays.
  blocked_by_a_mover_or_nothing();
}

}  // namespace pabt::planner::manipulation
