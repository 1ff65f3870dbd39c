#pragma once

// `pabt summarize`'s failure-class table: how many runs of each scenario and executive missed
// their goal for each reason (docs/batch.md, "Failure classes").

#include <cstddef>
#include <iosfwd>
#include <string>
#include <vector>

#include "executive/batch/result_line.hpp"

namespace pabt::batch {

/// Runs per (scenario, executive, failure class), over the disturbed runs that carry a class.
struct FailureCount {
  std::string scenario;
  std::string executive;
  std::string failure_class;
  std::size_t runs = 0;
  /// Of them, the runs whose outcome was the expected one (an `unachievable` scenario that
  /// named its condition): expected failures, not regressions.
  std::size_t expected = 0;
};

/// Sorted by scenario, executive, then the class.
std::vector<FailureCount> count_failure_classes(const std::vector<ResultLine>& lines);

/// The table, then one line of totals per class; "failure classes: none" when no run missed its
/// goal.
void print_failure_classes(const std::vector<ResultLine>& lines, std::ostream& out, bool markdown);

}  // namespace pabt::batch
