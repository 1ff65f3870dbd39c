#pragma once

#include <functional>
#include <string>

#include "planner/manipulation/world_action.hpp"

namespace pabt::planner::manipulation {

/// Pick(arm, object) and PickSide(arm, object): open the gripper, reach the pre-grasp,
/// approach, close, check that the world reports the object held, lift, tuck. The grasp is
/// chosen at each start from where the object is then: the first feasible candidate of the
/// family. `resample()` skips one more candidate, so the next attempt uses another grasp.
class PickAction final : public WorldAction {
 public:
  PickAction(ManipulationContext& ctx, std::size_t arm, std::string object, GraspFamily family)
      : WorldAction(ctx), arm_(arm), object_(std::move(object)), family_(family) {}
  bool resample() override {
    ++skip_;
    return true;
  }

 private:
  std::vector<Step> script() override;
  void on_attempt_failed() override;
  std::size_t arm_;
  std::string object_;
  GraspFamily family_;
  std::size_t skip_ = 0;
};

/// Place(arm, object, placement): carry the held object's centre to a sampled placement (a
/// bound place, `goal_zone#1`), release it, retreat, tuck. `resample()` draws a new placement
/// in the same region under the same name, for when the old one has been taken meanwhile.
class PlaceAction final : public WorldAction {
 public:
  PlaceAction(ManipulationContext& ctx, std::size_t arm, std::string object, std::string placement)
      : WorldAction(ctx), arm_(arm), object_(std::move(object)), placement_(std::move(placement)) {}
  bool resample() override;
  /// The preconditions that name the placement it sampled (`reachable(arm, goal_zone#2)`).
  bool samples_decide(const Literal& literal) const override;

 private:
  std::vector<Step> script() override;
  void on_attempt_failed() override;
  std::size_t arm_;
  std::string object_;
  std::string placement_;
};

/// PutDown(arm, object): put the held object down on the floor within reach, on a free spot
/// that keeps clear of the robot's routes (also used to move a blocking object aside). When
/// there is none within reach from where the base stands (in a doorway, between walls and the
/// way through), it first drives a short way to a base pose from which there is one.
class PutDownAction final : public WorldAction {
 public:
  /// A further test of a candidate spot (the object's centre on the floor, world frame): what
  /// else it must keep clear of (MakeRoom: the placement it empties and every region).
  using SpotFilter = std::function<bool(const Eigen::Vector2d& centre)>;

  PutDownAction(ManipulationContext& ctx, std::size_t arm, std::string object,
                SpotFilter also_clear = {})
      : WorldAction(ctx),
        arm_(arm),
        object_(std::move(object)),
        also_clear_(std::move(also_clear)) {}

 private:
  std::vector<Step> script() override;
  /// A free spot on the floor that the arm reaches from `base`, off the base and clear of the
  /// robot's routes.
  std::optional<Eigen::Vector3d> free_spot(const world::Pose2& base);
  /// A route to a base pose near the robot from which there is a free spot; nullopt when none
  /// of the tries finds one.
  std::optional<Route> detour_to_a_free_spot();
  std::size_t arm_;
  std::string object_;
  SpotFilter also_clear_;
};

/// Samples a free placement of `object`'s shape in `region` (FCL, leaving out the object
/// itself); nullopt when none of `tries` fits. Shared by Place's binding and resampling.
std::optional<Eigen::Isometry3d> sample_free_placement(ManipulationContext& ctx,
                                                       const std::string& object,
                                                       const world::RegionSpec& region,
                                                       std::string* why_not = nullptr);

}  // namespace pabt::planner::manipulation
