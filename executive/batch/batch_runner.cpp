#include "executive/batch/batch_runner.hpp"

#include <signal.h>

#include <chrono>
#include <cstdlib>
#include <fstream>
#include <list>
#include <map>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <thread>

#include "executive/batch/child_process.hpp"

namespace pabt::batch {

namespace {

volatile sig_atomic_t g_interrupted = 0;

extern "C" void on_interrupt(int) {
  g_interrupted = 1;
}

// SIGINT and SIGTERM set the flag while the batch runs; the old handlers come back after.
class InterruptGuard {
 public:
  InterruptGuard() {
    g_interrupted = 0;
    struct sigaction sa {};
    sa.sa_handler = on_interrupt;
    sigemptyset(&sa.sa_mask);
    sigaction(SIGINT, &sa, &old_int_);
    sigaction(SIGTERM, &sa, &old_term_);
  }
  ~InterruptGuard() {
    sigaction(SIGINT, &old_int_, nullptr);
    sigaction(SIGTERM, &old_term_, nullptr);
  }
  InterruptGuard(const InterruptGuard&) = delete;
  InterruptGuard& operator=(const InterruptGuard&) = delete;

 private:
  struct sigaction old_int_ {};
  struct sigaction old_term_ {};
};

// A private folder for the children's reports and error output, removed at the end.
class ScratchDir {
 public:
  ScratchDir() {
    std::string pattern = (std::filesystem::temp_directory_path() / "pabt-batch-XXXXXX").string();
    if (mkdtemp(pattern.data()) == nullptr) {
      throw std::runtime_error("cannot create a scratch folder under " +
                               std::filesystem::temp_directory_path().string());
    }
    path_ = pattern;
  }
  ~ScratchDir() {
    std::error_code ec;
    std::filesystem::remove_all(path_, ec);
  }
  ScratchDir(const ScratchDir&) = delete;
  ScratchDir& operator=(const ScratchDir&) = delete;
  const std::filesystem::path& path() const { return path_; }

 private:
  std::filesystem::path path_;
};

std::optional<std::string> read_file(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  if (!in) return std::nullopt;
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

struct Running {
  std::size_t position = 0;  // in the job list given to run_batch
  JobInfo info;
  ChildProcess child;
  std::filesystem::path report, errors;
};

// The line a finished child leaves: its report when it wrote one, else why not.
ResultLine finish(const Job& job, const Running& r, const ChildExit& exit,
                  const BatchOptions& options) {
  const std::string err_text = read_file(r.errors).value_or("");
  const bool exited_normally = !exit.timed_out && exit.signal == 0;
  if (exited_normally && (exit.exit_code == 0 || exit.exit_code == 1)) {
    if (const auto report = read_file(r.report)) {
      try {
        return result_from_report(job, *report, r.info.expected_outcome);
      } catch (const std::exception& e) {
        return result_from_error(job, r.info.scenario, r.info.expected_outcome,
                                 std::string("unreadable run report: ") + e.what(),
                                 exit.wall_seconds);
      }
    }
  }
  std::string why = exit.describe(options.timeout_seconds);
  if (exited_normally && (exit.exit_code == 0 || exit.exit_code == 1)) why += ", but no report";
  const std::string message = last_line(err_text);
  if (!message.empty()) why += ": " + message;
  return result_from_error(job, r.info.scenario, r.info.expected_outcome, why, exit.wall_seconds);
}

}  // namespace

std::filesystem::path job_trace(const std::filesystem::path& trace_dir, std::size_t job_index) {
  return trace_dir / ("job-" + std::to_string(job_index) + ".trace.jsonl");
}

std::string last_line(const std::string& text, std::size_t max_chars) {
  std::size_t end = text.find_last_not_of(" \t\r\n");
  if (end == std::string::npos) return {};
  const std::size_t begin = text.rfind('\n', end);
  std::string line = text.substr(begin == std::string::npos ? 0 : begin + 1,
                                 end + 1 - (begin == std::string::npos ? 0 : begin + 1));
  if (line.size() > max_chars) line = line.substr(0, max_chars) + "...";
  return line;
}

BatchSummary run_batch(const std::vector<Job>& jobs, const BatchOptions& options,
                       const BatchCallbacks& cb) {
  const auto started = std::chrono::steady_clock::now();
  const InterruptGuard interrupts;
  const ScratchDir scratch;
  const std::size_t parallel = std::max<std::size_t>(1, options.parallel);

  BatchSummary summary;
  BatchProgress progress{jobs.size(), 0, 0, 0, 0.0};
  std::map<std::size_t, ResultLine> finished;  // by position, until all before it are out
  std::size_t next_out = 0;
  auto deliver = [&](std::size_t position, ResultLine line) {
    ++progress.done;
    if (!line.error.empty()) ++progress.failed;
    finished.emplace(position, std::move(line));
    for (auto it = finished.find(next_out); it != finished.end(); it = finished.find(next_out)) {
      if (!it->second.error.empty()) ++summary.failed;
      cb.on_result(it->second);
      finished.erase(it);
      ++next_out;
    }
  };
  auto last_progress = started;
  auto report_progress = [&] {
    if (!cb.on_progress) return;
    last_progress = std::chrono::steady_clock::now();
    progress.elapsed_seconds = std::chrono::duration<double>(last_progress - started).count();
    cb.on_progress(progress);
  };
  // A describe() that throws is a scenario that does not load, like any other.
  auto describe = [&](const Job& job) {
    try {
      return cb.describe(job);
    } catch (const std::exception& e) {
      return JobInfo{job.file.stem().string(), "", e.what()};
    }
  };

  std::list<Running> running;  // a list: children are never moved once started
  std::size_t next_job = 0;
  report_progress();
  while ((next_job < jobs.size() || !running.empty()) && g_interrupted == 0) {
    bool changed = false;
    while (running.size() < parallel && next_job < jobs.size()) {
      const std::size_t position = next_job++;
      const Job& job = jobs[position];
      JobInfo info = describe(job);
      if (!info.load_error.empty()) {
        deliver(position,
                result_from_error(job, info.scenario, info.expected_outcome, info.load_error, 0.0));
        changed = true;
        continue;
      }
      const std::string stem = "job-" + std::to_string(job.index);
      const auto report = scratch.path() / (stem + ".json");
      const auto errors = scratch.path() / (stem + ".err");
      std::vector<std::string> argv = {options.program.string(),
                                       "run",
                                       job.file.string(),
                                       "--seed",
                                       std::to_string(job.seed),
                                       "--executive",
                                       job.executive,
                                       "--quiet",
                                       "--report",
                                       report.string()};
      if (job.undisturbed) argv.push_back("--without-disturbances");
      if (!options.trace_dir.empty()) {
        argv.insert(argv.end(), {"--trace", job_trace(options.trace_dir, job.index).string()});
      }
      argv.insert(argv.end(), options.extra_run_args.begin(), options.extra_run_args.end());
      running.push_back(
          {position, std::move(info), ChildProcess(argv, "/dev/null", errors), report, errors});
      changed = true;
    }
    for (auto it = running.begin(); it != running.end();) {
      if (const auto exit = it->child.poll()) {
        deliver(it->position, finish(jobs[it->position], *it, *exit, options));
        std::error_code ec;
        std::filesystem::remove(it->report, ec);
        std::filesystem::remove(it->errors, ec);
        it = running.erase(it);
        changed = true;
        continue;
      }
      if (!it->child.timed_out() && it->child.elapsed_seconds() > options.timeout_seconds) {
        it->child.kill_for_timeout();
      }
      ++it;
    }
    progress.running = running.size();
    // The elapsed time on a progress bar moves even while nothing finishes.
    const bool stale = std::chrono::steady_clock::now() - last_progress > std::chrono::seconds(1);
    if (changed || stale) report_progress();
    if (!changed) std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  // Interrupted: the children still running are killed (by their destructors) and dropped.
  summary.interrupted = g_interrupted != 0;
  running.clear();
  summary.runs = next_out;
  report_progress();
  return summary;
}

}  // namespace pabt::batch
