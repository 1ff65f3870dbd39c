#pragma once

// Child processes for the batch: each run is its own process, so that a run that crashes or
// hangs costs only that run (POSIX: fork/exec, waitpid, process groups).

#include <sys/types.h>
#include <chrono>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace pabt::batch {

/// How a child ended.
struct ChildExit {
  int exit_code = -1;  ///< when it exited; -1 otherwise
  int signal = 0;      ///< the signal that killed it; 0 otherwise
  bool timed_out = false;
  double wall_seconds = 0.0;
  /// "exit code 2", "killed by signal 11 (Segmentation fault)", "timed out after 5 s".
  std::string describe(double timeout_seconds) const;
};

/// An anonymous file in memory (Linux memfd_create): it has no name in any folder, so nothing
/// is left behind whatever ends the batch, SIGKILL included; it is gone when the last
/// descriptor on it closes. The batch's children write their reports and error output to
/// these (given as descriptors, see `InheritedFd`) instead of to files in a scratch folder.
class MemoryFile {
 public:
  /// Throws std::runtime_error when the kernel refuses one. `name` only shows in /proc.
  explicit MemoryFile(const char* name);
  MemoryFile(MemoryFile&& other) noexcept;
  MemoryFile& operator=(MemoryFile&&) = delete;
  MemoryFile(const MemoryFile&) = delete;
  MemoryFile& operator=(const MemoryFile&) = delete;
  ~MemoryFile();

  /// The parent's descriptor (close-on-exec: a child gets it only through `InheritedFd`).
  int fd() const { return fd_; }
  /// Everything written to it so far, from the start.
  std::string contents() const;

 private:
  int fd_ = -1;
};

/// A descriptor of the parent's that the child gets as descriptor `child_fd`: 1 and 2 for its
/// standard output and error, 3, 4, ... for files it opens as `/dev/fd/N` (`--report
/// /dev/fd/3`).
struct InheritedFd {
  int child_fd = -1;
  int parent_fd = -1;
};

/// One running child: `argv[0]` executed with `argv`, standard input and output from and to
/// /dev/null unless `fds` gives them, and the descriptors `fds`. It leads its own process
/// group, so that killing it also kills whatever it started, and it is killed (SIGKILL) when
/// the parent dies, however the parent dies (Linux PR_SET_PDEATHSIG): no run outlives its
/// batch. (The kernel sends it when the thread that started the child ends: start children
/// from a thread that lives as long as they should.)
class ChildProcess {
 public:
  /// Starts the child. Throws std::runtime_error when fork fails; a program that cannot be
  /// executed makes the child exit with code 127 and a message on its standard error.
  ChildProcess(const std::vector<std::string>& argv, const std::vector<InheritedFd>& fds);
  ChildProcess(ChildProcess&& other) noexcept;
  ChildProcess& operator=(ChildProcess&&) = delete;
  ChildProcess(const ChildProcess&) = delete;
  ChildProcess& operator=(const ChildProcess&) = delete;
  /// Kills and reaps a child that is still running.
  ~ChildProcess();

  /// Reaps the child if it has ended (without waiting).
  std::optional<ChildExit> poll();
  /// Kills the whole process group (SIGKILL); `poll` then reports `timed_out`.
  void kill_for_timeout();
  /// Kills the whole process group (SIGKILL), without marking a timeout.
  void kill();
  double elapsed_seconds() const;
  bool timed_out() const { return timed_out_; }
  pid_t pid() const { return pid_; }

 private:
  pid_t pid_ = -1;
  bool timed_out_ = false;
  std::chrono::steady_clock::time_point started_;
};

/// The program running now (`/proc/self/exe`), for the batch to run itself.
std::filesystem::path current_executable();

}  // namespace pabt::batch
