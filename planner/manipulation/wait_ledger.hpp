#pragma once

#include <map>
#include <string>
#include <string_view>

namespace pabt::planner::manipulation {

/// How long the robot has waited, all told, for each mover that stood in its way, since the way
/// was last seen clear of it. The wait bound (`DomainParams::wait_timeout`,
/// `limits.wait_timeout`) is a bound on this sum, not on one `WaitUntilClear` node: a mover
/// parked for good in the only doorway blocks every route the planner can draw behind it (a
/// new placement, a new base pose, the same literal expanded elsewhere), and each of those
/// would otherwise bring a new wait node with a fresh bound of its own
/// (tests/scenarios/robust/parked_cart.yaml). Once the sum exceeds the budget, no wait for
/// that mover is offered or continued until it has been seen out of the way.
///
/// Per mover, not per route: what the robot learned by waiting is that the mover does not
/// move on, wherever it stands in the way. A mover that does leave (it crosses, it stops for
/// a while) starts afresh the next time it blocks.
class WaitLedger {
 public:
  /// `budget`: seconds of simulated time.
  explicit WaitLedger(double budget) : budget_(budget) {}

  /// The robot waited `seconds` more while `mover` blocked its way.
  void charge(const std::string& mover, double seconds);
  /// `mover` was seen out of the way: waiting for it starts afresh.
  void cleared(std::string_view mover);
  /// Seconds waited for `mover` since it was last seen out of the way.
  double waited(std::string_view mover) const;
  /// More than the budget was waited for `mover`: waiting longer is not expected to help.
  bool spent(std::string_view mover) const { return waited(mover) > budget_; }
  double budget() const { return budget_; }

 private:
  double budget_;
  std::map<std::string, double, std::less<>> waited_;
};

}  // namespace pabt::planner::manipulation
