#pragma once

#include <cstdint>
#include <functional>

#include "bt/leaf.hpp"

namespace pabt::bt {

/// An action: starts an activity, reports RUNNING while it goes on, and SUCCESS or FAILURE.
///
/// Hooks for a kind of action: `on_start()` begins the activity (and may finish it at once),
/// `on_running()` is called on later ticks while it runs, `on_halted()` when it is preempted.
///
/// ## Preemption order: halts before starts
/// Two actions must never run at once, not even for a moment (BehaviorTree.CPP issue #1031:
/// there the new action is started before the old one is halted). A reactive parent only
/// learns that it switches after a child to its left has already returned RUNNING, so the
/// guarantee cannot come from the order of calls inside one control node. It comes from the
/// tick as a whole: when a tick reaches an IDLE action, the action does not start yet; it
/// returns RUNNING and queues itself in the tick context. `Tree::tick()` calls `on_start()`
/// for the queued actions only after the root has returned, that is after every halt that
/// this tick causes has been carried out. An action halted in the very tick that queued it
/// is simply dropped from the queue: it never started, so it gets no `on_halted()`.
///
/// The price is one tick of latency for actions that would finish inside `on_start()`:
/// their result is reported at the next tick.
class Action : public Leaf {
 public:
  /// Where the action is in its life cycle.
  enum class Phase : std::uint8_t {
    Idle,          ///< not started
    StartPending,  ///< reached by this tick; starts when the tick's halts are done
    Running,       ///< `on_start()` returned RUNNING; `on_running()` is called on ticks
    Finished,      ///< `on_start()` finished at once; the result is reported at the next tick
  };
  Phase phase() const { return phase_; }

  /// Retires the action: from now on a tick that reaches it while it is idle gets FAILURE at
  /// once and the action is never started again (a planner retires an action whose attempts
  /// are used up, so that its parent moves on to the next alternative instead of starting it
  /// a fourth time). A running action finishes its attempt first.
  void retire() { retired_ = true; }
  bool retired() const { return retired_; }

 protected:
  Action() : Leaf(NodeKind::Action) {}

  /// Begins the activity. Return RUNNING, or SUCCESS/FAILURE if it is already over.
  virtual Status on_start() = 0;
  /// The activity goes on: called on every tick after a start that returned RUNNING.
  virtual Status on_running() = 0;
  /// The activity is preempted while running: stop it (and leave the robot at rest).
  virtual void on_halted() = 0;

 private:
  friend class Tree;

  Status on_tick(TickContext& ctx) final;
  void on_halt(TickContext& ctx) final;
  /// Called by the tree after the tick's halts.
  void start(TickContext& ctx);

  Phase phase_ = Phase::Idle;
  bool retired_ = false;
  Status finished_with_ = Status::Idle;
};

/// An action made of three callables (any may be empty: start then counts as SUCCESS,
/// running as RUNNING, halted as nothing). Handy for tests and scripted leaves.
struct ActionHooks {
  std::function<Status()> start{};
  std::function<Status()> running{};
  std::function<void()> halted{};
};

class FunctionAction final : public Action {
 public:
  explicit FunctionAction(ActionHooks hooks) : hooks_(std::move(hooks)) {}

 private:
  Status on_start() override { return hooks_.start ? hooks_.start() : Status::Success; }
  Status on_running() override { return hooks_.running ? hooks_.running() : Status::Running; }
  void on_halted() override {
    if (hooks_.halted) hooks_.halted();
  }
  ActionHooks hooks_;
};

}  // namespace pabt::bt
