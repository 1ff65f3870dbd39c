#include "planner/manipulation/world_action.hpp"

#include <algorithm>

namespace pabt::planner::manipulation {

bt::Status WorldAction::on_start() {
  failure_.clear();
  command_ = world::kNoCommand;
  blocked_since_.reset();
  if (ctx_.sim().should_fail(type_id(), name())) {
    failure_ = "injected fault";
    return bt::Status::Failure;
  }
  steps_ = script();
  next_ = 0;
  return advance();
}

bt::Status WorldAction::advance() {
  while (next_ < steps_.size()) {
    const StepResult r = steps_[next_++]();
    switch (r.kind) {
      case StepResult::Kind::Fail:
        return fail(r.failure);
      case StepResult::Kind::Command:
        command_ = r.command;
        return bt::Status::Running;
      case StepResult::Kind::Done:
        break;
    }
  }
  command_ = world::kNoCommand;
  return bt::Status::Success;
}

bt::Status WorldAction::on_running() {
  if (blocked_since_ && command_ == world::kNoCommand) {
    const double now = ctx_.sim().time();
    if (now + 1e-9 < retry_at_) return bt::Status::Running;
    // The blocked step, once more from where the arm is now. While the mover still stands
    // where the arm must go, planning the motion fails too: that is more waiting, not failure.
    const StepResult r = steps_[next_ - 1]();
    switch (r.kind) {
      case StepResult::Kind::Fail:
        return wait_for_mover(r.failure);
      case StepResult::Kind::Command:
        command_ = r.command;
        return bt::Status::Running;
      case StepResult::Kind::Done:
        blocked_since_.reset();
        return advance();
    }
  }
  if (command_ == world::kNoCommand) return advance();
  const world::CommandStatus& s = ctx_.sim().command_status(command_);
  if (s.running()) return bt::Status::Running;
  if (s.failed()) {
    if (s.reason == world::FailureReason::Collision) {
      const auto movers = ctx_.sim().mover_names();
      if (std::find(movers.begin(), movers.end(), s.obstacle) != movers.end())
        return wait_for_mover(s.message);
    }
    return fail(s.message.empty() ? std::string(world::to_string(s.reason)) : s.message);
  }
  blocked_since_.reset();
  return advance();
}

bt::Status WorldAction::wait_for_mover(const std::string& why) {
  const double now = ctx_.sim().time();
  if (!blocked_since_) blocked_since_ = now;
  if (now - *blocked_since_ > ctx_.params().wait_timeout) {
    return fail(why + " (waited " + std::to_string(int(ctx_.params().wait_timeout)) +
                " s for a mover to pass)");
  }
  command_ = world::kNoCommand;
  retry_at_ = now + ctx_.params().mover_retry_period;
  return bt::Status::Running;
}

void WorldAction::on_halted() {
  if (command_ != world::kNoCommand) ctx_.sim().cancel(command_);
  command_ = world::kNoCommand;
  blocked_since_.reset();
  steps_.clear();
}

bt::Status WorldAction::fail(std::string why) {
  failure_ = std::move(why);
  if (command_ != world::kNoCommand) ctx_.sim().cancel(command_);
  command_ = world::kNoCommand;
  steps_.clear();
  blocked_since_.reset();
  on_attempt_failed();
  return bt::Status::Failure;
}

}  // namespace pabt::planner::manipulation
