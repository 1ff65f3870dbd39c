#include "planner/manipulation/wait_ledger.hpp"

namespace pabt::planner::manipulation {

void WaitLedger::charge(const std::string& mover, double seconds) {
  if (seconds > 0.0) waited_[mover] += seconds;
}

void WaitLedger::cleared(std::string_view mover) {
  if (const auto it = waited_.find(mover); it != waited_.end()) waited_.erase(it);
}

double WaitLedger::waited(std::string_view mover) const {
  const auto it = waited_.find(mover);
  return it == waited_.end() ? 0.0 : it->second;
}

}  // namespace pabt::planner::manipulation
