#include "bt/action.hpp"

namespace pabt::bt {

Status Action::on_tick(TickContext& ctx) {
  switch (phase_) {
    case Phase::Idle:
      if (retired_) return Status::Failure;
      phase_ = Phase::StartPending;
      ctx.pending_starts.push_back(this);
      return Status::Running;
    case Phase::StartPending:  // reached twice in one tick: still waiting for the start
      return Status::Running;
    case Phase::Finished:
      phase_ = Phase::Idle;
      return finished_with_;
    case Phase::Running:
      break;
  }
  const Status s = on_running();
  if (s != Status::Running) {
    phase_ = Phase::Idle;
    if (ctx.observer != nullptr) ctx.observer->on_action_end(*this, s);
  }
  return s;
}

void Action::on_halt(TickContext& /*ctx*/) {
  // A pending start is dropped by the tree when it sees the phase is no longer
  // StartPending; a finished-at-start action has nothing left to stop.
  if (phase_ == Phase::Running) on_halted();
  phase_ = Phase::Idle;
}

void Action::start(TickContext& ctx) {
  if (phase_ != Phase::StartPending) return;  // halted in the tick that queued it
  if (ctx.observer != nullptr) ctx.observer->on_action_start(*this);
  const Status s = on_start();
  if (s == Status::Running) {
    phase_ = Phase::Running;
    return;
  }
  phase_ = Phase::Finished;
  finished_with_ = s;
  if (ctx.observer != nullptr) ctx.observer->on_action_end(*this, s);
}

}  // namespace pabt::bt
