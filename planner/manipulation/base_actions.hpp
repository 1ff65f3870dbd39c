#pragma once

#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "planner/manipulation/wait_ledger.hpp"
#include "planner/manipulation/world_action.hpp"

namespace pabt::planner::manipulation {

/// A step that drives the base along `path` (which starts at the current pose) at the domain's
/// base speed and turn rate; done at once for an empty path. Shared by the base actions and
/// PutDown's short drive to a free spot.
WorldAction::StepResult drive(ManipulationContext& ctx, std::vector<world::Pose2> path);

/// Appends the steps that bring every working arm to its travel configuration (lifting it
/// clear of what it touches first, and backing the base off when the tucked arm would touch
/// something where it stands: `back_off_for_tuck`), as the base's routes are planned with the
/// arms tucked.
/// Shared by the base actions and PutDown's short drive.
void append_tuck(std::vector<WorldAction::Step>& steps, ManipulationContext& ctx);

/// MoveTo(arm, place): drive to the base pose bound for reaching `place` with `arm`, along the
/// route bound with it. The route is resumed from the nearest point when the robot is near it
/// (after a preemption), and re-planned only when the robot has wandered off it. When the
/// place is an object that has moved since the goal was bound (thrown, slipped, pushed), a
/// new goal is bound first. The action fails if, on arrival, the arm does not reach the place.
/// `resample()` binds a new base pose and route, for when the old goal has become unusable.
class MoveToAction final : public WorldAction {
 public:
  MoveToAction(ManipulationContext& ctx, std::size_t arm, std::string place)
      : WorldAction(ctx), arm_(arm), place_(std::move(place)) {}
  bool resample() override;

 private:
  std::vector<Step> script() override;
  /// The rest of the bound route from where the base is (bound afresh when the target moved or
  /// the route would shut the robot in, planned afresh when the base is off it); nullopt, with
  /// `why`, when there is none.
  std::optional<std::vector<world::Pose2>> way_from_here(std::string& why);
  std::size_t arm_;
  std::string place_;
};

/// GoTo(place): drive to a base pose (a push start) or onto the charger; the route is planned
/// from wherever the robot is when it starts.
class GoToAction final : public WorldAction {
 public:
  GoToAction(ManipulationContext& ctx, std::string place)
      : WorldAction(ctx), place_(std::move(place)) {}

 private:
  std::vector<Step> script() override;
  std::string place_;
};

/// PushAside(object, place): from its push start, drive straight through the object so that it
/// is pushed off the route to `place`.
class PushAction final : public WorldAction {
 public:
  PushAction(ManipulationContext& ctx, std::string object, std::string push_start)
      : WorldAction(ctx), object_(std::move(object)), push_start_(std::move(push_start)) {}

 private:
  std::vector<Step> script() override;
  std::string object_;
  std::string push_start_;
};

/// Recharge: charge at the charger until the battery is full.
class RechargeAction final : public WorldAction {
 public:
  explicit RechargeAction(ManipulationContext& ctx) : WorldAction(ctx) {}

 private:
  std::vector<Step> script() override;
};

/// WaitUntilClear(place): stand still while a moving obstacle crosses the route; the PPA
/// subtree above stops it as soon as `path_clear(place)` holds. Fails when the robot has waited
/// for the mover that blocks the route longer than `DomainParams::wait_timeout` all told
/// (`WaitLedger`: per mover, over every wait node and attempt, since the mover was last seen
/// out of the way), and then gives up (`gave_up`): a retry would only fail again. Fails at once
/// when what blocks the route now is not a mover (the cleaner has passed, but an object stands
/// on the route): waiting cannot clear that, and the time is better spent on the subtree's
/// other ways to clear it.
class WaitAction final : public PlannedAction {
 public:
  WaitAction(ManipulationContext& ctx, std::shared_ptr<WaitLedger> waits, std::string place)
      : ctx_(ctx), waits_(std::move(waits)), place_(std::move(place)) {}
  bool gave_up() const override { return gave_up_; }

 private:
  bt::Status on_start() override;
  bt::Status on_running() override;
  void on_halted() override;
  /// Looks at the route now: true when a mover or nothing blocks it (remembering which mover,
  /// and telling the ledger when the route is clear).
  bool blocked_by_a_mover_or_nothing();
  /// Fails when the wait for the mover is spent.
  std::optional<bt::Status> give_up_if_spent();
  std::string failure_reason() const override { return failure_; }
  ManipulationContext& ctx_;
  std::shared_ptr<WaitLedger> waits_;
  std::string place_;
  double last_ = 0.0;    // when the wait was last charged to the ledger
  std::string blocker_;  // what blocked the route last
  bool blocked_ = true;  // whether anything blocked it at the last look
  bool gave_up_ = false;
  std::string failure_;
};

}  // namespace pabt::planner::manipulation
