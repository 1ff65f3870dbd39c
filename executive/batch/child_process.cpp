#include "executive/batch/child_process.hpp"

#include <fcntl.h>
#include <signal.h>
#include <sys/mman.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <stdexcept>

namespace pabt::batch {

namespace {

// In the child, between fork and exec: only async-signal-safe calls. `spare` has room for
// one descriptor per entry of `fds`.
[[noreturn]] void exec_child(char* const* argv, const InheritedFd* fds, std::size_t nfds,
                             int* spare, pid_t parent) {
  // Killed with the parent: set first, then checked against a parent that died before it was
  // set (the child was then already handed to another process).
  prctl(PR_SET_PDEATHSIG, SIGKILL);
  if (getppid() != parent) _exit(125);
  setpgid(0, 0);
  // Batch workers must not inherit the parent's handlers or blocked signals.
  sigset_t none;
  sigemptyset(&none);
  sigprocmask(SIG_SETMASK, &none, nullptr);
  signal(SIGINT, SIG_DFL);
  signal(SIGTERM, SIG_DFL);
  // Every given descriptor is first moved out of the way, so that placing one cannot
  // overwrite another that is still to be placed.
  for (std::size_t i = 0; i < nfds; ++i) {
    spare[i] = fcntl(fds[i].parent_fd, F_DUPFD_CLOEXEC, 10);
    if (spare[i] < 0) _exit(126);
  }
  const int null_fd = open("/dev/null", O_RDWR);
  if (null_fd < 0) _exit(126);
  dup2(null_fd, STDIN_FILENO);
  dup2(null_fd, STDOUT_FILENO);
  for (std::size_t i = 0; i < nfds; ++i) {
    if (dup2(spare[i], fds[i].child_fd) < 0) _exit(126);  // dup2 clears close-on-exec
  }
  execv(argv[0], argv);
  const char* what = "cannot execute the batch worker program: ";
  const char* why = strerror(errno);
  (void)!write(STDERR_FILENO, what, strlen(what));
  (void)!write(STDERR_FILENO, why, strlen(why));
  (void)!write(STDERR_FILENO, "\n", 1);
  _exit(127);
}

}  // namespace

std::string ChildExit::describe(double timeout_seconds) const {
  if (timed_out) {
    char buf[64];
    std::snprintf(buf, sizeof buf, "timed out after %g s (killed)", timeout_seconds);
    return buf;
  }
  if (signal != 0) {
    return "killed by signal " + std::to_string(signal) + " (" + strsignal(signal) + ")";
  }
  return "exit code " + std::to_string(exit_code);
}

MemoryFile::MemoryFile(const char* name) : fd_(memfd_create(name, MFD_CLOEXEC)) {
  if (fd_ < 0) {
    throw std::runtime_error(std::string("cannot create an in-memory file: ") + strerror(errno));
  }
}

MemoryFile::MemoryFile(MemoryFile&& other) noexcept : fd_(other.fd_) {
  other.fd_ = -1;
}

MemoryFile::~MemoryFile() {
  if (fd_ >= 0) close(fd_);
}

std::string MemoryFile::contents() const {
  std::string text;
  char buf[65536];
  for (off_t at = 0;;) {
    const ssize_t n = pread(fd_, buf, sizeof buf, at);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) break;
    text.append(buf, static_cast<std::size_t>(n));
    at += n;
  }
  return text;
}

ChildProcess::ChildProcess(const std::vector<std::string>& argv,
                           const std::vector<InheritedFd>& fds)
    : started_(std::chrono::steady_clock::now()) {
  if (argv.empty()) throw std::invalid_argument("ChildProcess: no program");
  // Everything the child needs is prepared before fork: after it, no allocation.
  std::vector<char*> args;
  for (const std::string& a : argv)
    args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);
  std::vector<int> spare(fds.size() + 1);
  const pid_t parent = getpid();
  pid_ = fork();
  if (pid_ < 0) throw std::runtime_error(std::string("fork failed: ") + strerror(errno));
  if (pid_ == 0) exec_child(args.data(), fds.data(), fds.size(), spare.data(), parent);
  // Also set here: the parent may signal the group before the child got to run.
  setpgid(pid_, pid_);
}

ChildProcess::ChildProcess(ChildProcess&& other) noexcept
    : pid_(other.pid_), timed_out_(other.timed_out_), started_(other.started_) {
  other.pid_ = -1;
}

ChildProcess::~ChildProcess() {
  if (pid_ <= 0) return;
  kill();
  int status = 0;
  while (waitpid(pid_, &status, 0) < 0 && errno == EINTR) {
  }
}

std::optional<ChildExit> ChildProcess::poll() {
  if (pid_ <= 0) return std::nullopt;
  // Looked at without reaping first: while the child is a zombie its process group id cannot
  // be reused, so that whatever it left running in its group can be killed safely.
  siginfo_t info{};
  if (waitid(P_PID, static_cast<id_t>(pid_), &info, WEXITED | WNOHANG | WNOWAIT) != 0 ||
      info.si_pid != pid_) {
    return std::nullopt;
  }
  ::kill(-pid_, SIGKILL);
  int status = 0;
  while (waitpid(pid_, &status, 0) < 0 && errno == EINTR) {
  }
  pid_ = -1;
  ChildExit e;
  e.wall_seconds = elapsed_seconds();
  e.timed_out = timed_out_;
  if (WIFEXITED(status)) e.exit_code = WEXITSTATUS(status);
  if (WIFSIGNALED(status)) e.signal = WTERMSIG(status);
  return e;
}

void ChildProcess::kill_for_timeout() {
  timed_out_ = true;
  kill();
}

void ChildProcess::kill() {
  if (pid_ > 0) ::kill(-pid_, SIGKILL);
}

double ChildProcess::elapsed_seconds() const {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - started_).count();
}

std::filesystem::path current_executable() {
  std::error_code ec;
  const auto p = std::filesystem::read_symlink("/proc/self/exe", ec);
  if (ec) throw std::runtime_error("cannot find this program's path: " + ec.message());
  return p;
}

}  // namespace pabt::batch
