#pragma once

#include "bt/control_node.hpp"

namespace pabt::bt {

/// The fallback that PA-BT grows: `(condition, alternative_1, …, alternative_k)`, where each
/// alternative is a `Sequence(pre_1 … pre_n, action)` that achieves the condition.
///
/// Semantics (docs/architecture.md, step 3):
/// - The condition, child 0, is ticked on *every* tick. When it holds, the node returns
///   SUCCESS at once and halts the alternative that was running: the goal of the subplan came
///   true by itself (the sphere left the path), so the subplan is dropped.
/// - Among the alternatives the node has memory: the running one is resumed, the ones that
///   failed are skipped, so that the next alternative takes over when one fails (fault
///   tolerance) instead of the failed one being retried at once.
/// - The memory is cleared when the node returns SUCCESS or FAILURE or is halted.
///
/// It behaves exactly like `Fallback(condition, FallbackWithMemory(alternatives…))`, which is
/// also how it is exported to BehaviorTree.CPP XML; as one node it keeps the shape of the
/// paper's trees and lets the planner find the condition it expanded.
class PpaFallback final : public ControlNode {
 public:
  PpaFallback() : ControlNode(NodeKind::PpaFallback) {}

  /// The condition the subtree achieves (child 0); null while the node has no children.
  Node* condition() const { return children_.empty() ? nullptr : children_.front(); }
  /// Index of the alternative (>= 1) the next tick resumes at.
  std::size_t current_child() const { return current_; }

 private:
  Status on_tick(TickContext& ctx) override;
  void on_halt(TickContext& ctx) override;
  void on_child_inserted(std::size_t index) override;
  void on_child_removed(std::size_t index) override;
  void on_children_swapped(std::size_t a, std::size_t b) override;

  std::size_t current_ = 1;
};

}  // namespace pabt::bt
