#include "executive/run_recorder.hpp"

#include "bt/action.hpp"
#include "bt/ppa_fallback.hpp"

namespace pabt::executive {

void RunRecorder::on_tick(const bt::Node& node, bt::Status result) {
  if (trace_.enabled()) ticked_.emplace_back(node.id(), result);
}

namespace {

// Whether `action` was left because a condition it works for holds now: a PPA subtree above
// it halts its running alternative exactly when its condition succeeds (the action's own goal,
// or a goal further up that came true with it: lifting a blocking object clears the way).
bool halted_by_its_goal(const bt::Action& action) {
  for (const bt::Node* n = action.parent(); n != nullptr; n = n->parent()) {
    if (const auto* ppa = dynamic_cast<const bt::PpaFallback*>(n)) {
      if (ppa->condition() != nullptr && ppa->condition()->status() == bt::Status::Success) {
        return true;
      }
    }
  }
  return false;
}

}  // namespace

void RunRecorder::on_halt(const bt::Node& node) {
  ++report_.halts;
  std::string reason = "preempted";
  if (const auto* a = dynamic_cast<const bt::Action*>(&node)) {
    const bool achieved = halted_by_its_goal(*a);
    if (achieved) reason = "goal achieved";
    record_action(*a, ActionEvent::Kind::Halted, reason);
    report_.actions.back().goal_achieved = achieved;
  }
  if (trace_.enabled()) {
    const double t = now_();
    const bt::Node* n = &node;
    after_tick_.push_back([this, t, n, reason] { trace_.halt(t, *n, reason); });
  }
}

void RunRecorder::on_action_start(const bt::Action& action) {
  record_action(action, ActionEvent::Kind::Started);
}

void RunRecorder::on_action_end(const bt::Action& action, bt::Status result) {
  std::string reason = failure_reason_(action);
  record_action(
      action,
      result == bt::Status::Success ? ActionEvent::Kind::Succeeded : ActionEvent::Kind::Failed,
      std::move(reason));
}

void RunRecorder::record_action(const bt::Action& action, ActionEvent::Kind kind,
                                std::string reason) {
  ActionEvent e{now_(), kind, std::string(action.name()), std::string(action.type_id()),
                std::move(reason)};
  if (trace_.enabled()) {
    after_tick_.push_back([this, e, id = action.id()] { trace_.action(e.time, e, id); });
  }
  report_.actions.push_back(std::move(e));
}

void RunRecorder::end_tick(std::uint64_t tick, bt::Status result) {
  if (!trace_.enabled()) return;
  trace_.tick(now_(), tick, result, ticked_);
  ticked_.clear();
  for (auto& write : after_tick_)
    write();
  after_tick_.clear();
}

}  // namespace pabt::executive
