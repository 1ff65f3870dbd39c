#pragma once

// Command ownership for the robot's actuators. A durative action starts a controller by
// issuing a command and gets a `CommandId`; the command belongs to whoever holds that id. A
// new command on an actuator supersedes the old one (which fails with `Preempted`), and
// cancelling an old id never touches a newer command on the same actuator — the world half of
// "halts before starts" (docs/architecture.md).

#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace pabt::world {

/// Identifies one command for the whole life of a simulation (never reused; 0 is "none").
using CommandId = std::uint64_t;
inline constexpr CommandId kNoCommand = 0;

/// Where a command is: running, or finished with success or failure.
enum class CommandState { Running, Success, Failure };

/// Why a command failed.
enum class FailureReason {
  None,
  Blocked,       ///< the base would hit furniture, a wall, a mover or the floor's edge
  Collision,     ///< the arm would hit furniture, a mover or the robot itself
  Unreachable,   ///< the target is outside the joint limits, or malformed
  Broken,        ///< the arm is broken (fault)
  Preempted,     ///< a newer command took the actuator
  Cancelled,     ///< `cancel()` by its owner
  NotAtCharger,  ///< charging away from the charger
  BatteryEmpty,  ///< no charge left to move
};

std::string_view to_string(CommandState s);
std::string_view to_string(FailureReason r);

/// The state of one command, with a one-line explanation when it failed ("blocked by 'wall'").
struct CommandStatus {
  CommandState state = CommandState::Running;
  FailureReason reason = FailureReason::None;
  std::string message;
  /// Blocked, Collision: the body the motion would have hit (a scene name or `robot/<link>`).
  std::string obstacle;

  bool running() const { return state == CommandState::Running; }
  bool succeeded() const { return state == CommandState::Success; }
  bool failed() const { return state == CommandState::Failure; }
};

/// Issues command ids and remembers, per actuator, which command owns it.
class CommandRegistry {
 public:
  explicit CommandRegistry(std::size_t actuators) : current_(actuators, kNoCommand) {}

  /// A new running command on `actuator`; the running command it supersedes fails with
  /// `Preempted`.
  CommandId issue(std::size_t actuator);
  /// The running command that owns `actuator`, or `kNoCommand`.
  CommandId current(std::size_t actuator) const { return current_.at(actuator); }
  /// Throws `WorldError` for an id this registry did not issue.
  const CommandStatus& status(CommandId id) const;
  /// Ends a running command (no effect on one that has already ended).
  void finish(CommandId id, CommandState state, FailureReason reason = FailureReason::None,
              std::string message = {}, std::string obstacle = {});
  /// Ends `id` with `Cancelled` if it is still running; returns whether it was. Commands that
  /// superseded it are untouched.
  bool cancel(CommandId id);
  /// The actuator a command was issued on.
  std::size_t actuator_of(CommandId id) const;

 private:
  struct Record {
    std::size_t actuator;
    CommandStatus status;
  };
  Record& record(CommandId id);
  const Record& record(CommandId id) const;

  std::vector<Record> records_;  // index = id - 1
  std::vector<CommandId> current_;
};

}  // namespace pabt::world
