#pragma once

#include <functional>
#include <string>
#include <utility>
#include <vector>

#include "bt/observer.hpp"
#include "executive/run_report.hpp"
#include "executive/trace_writer.hpp"

namespace pabt::executive {

/// Watches the tree during a run: collects the nodes each tick reaches (for the trace), and
/// the starts, ends and halts of actions (for the report, the trace and the expectations).
class RunRecorder final : public bt::TickObserver {
 public:
  /// `failure_reason` says why an action failed (BoundDomain::failure_reason).
  RunRecorder(RunReport& report, TraceWriter& trace, std::function<double()> now,
              std::function<std::string(const bt::Action&)> failure_reason)
      : report_(report),
        trace_(trace),
        now_(std::move(now)),
        failure_reason_(std::move(failure_reason)) {}

  void on_tick(const bt::Node& node, bt::Status result) override;
  void on_halt(const bt::Node& node) override;
  void on_action_start(const bt::Action& action) override;
  void on_action_end(const bt::Action& action, bt::Status result) override;

  /// Writes the tick's line, then the halts and action events that happened during it.
  void end_tick(std::uint64_t tick, bt::Status result);

 private:
  void record_action(const bt::Action& action, ActionEvent::Kind kind, std::string reason = {});

  RunReport& report_;
  TraceWriter& trace_;
  std::function<double()> now_;
  std::function<std::string(const bt::Action&)> failure_reason_;
  std::vector<std::pair<bt::NodeId, bt::Status>> ticked_;
  std::vector<std::function<void()>> after_tick_;  // trace lines of halts and action events
};

}  // namespace pabt::executive
