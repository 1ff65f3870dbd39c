#include <cstdio>
#include <fstream>
#include <iostream>
#include <thread>

#include "executive/batch/batch_runner.hpp"
#include "executive/batch/child_process.hpp"
#include "executive/batch/progress_display.hpp"
#include "executive/batch/resume.hpp"
#include "executive/cli/batch_pages.hpp"
#include "executive/cli/commands.hpp"
#include "executive/cli/flag_checks.hpp"
#include "executive/value_ranges.hpp"
#include "executive/yaml_scalars.hpp"

namespace pabt::cli {

namespace {

constexpr int kExitInterrupted = 130;            // as a shell reports a program ended by Ctrl-C
constexpr std::int64_t kMaxParallelRuns = 1024;  // --jobs
// Runs (files x seeds x executives) in one batch: a million lines of results, ~1 GB; the job
// list of a billion would not fit in memory.
constexpr std::uint64_t kMaxBatchRuns = 1'000'000;

struct BatchArgs {
  std::vector<std::string> files;
  std::vector<std::string> plugins;
  std::string seeds;
  std::string executive = "pabt";
  std::size_t jobs = std::max(1u, std::thread::hardware_concurrency());
  std::string shard = "0/1";
  std::string out;
  double timeout = 600.0;
  std::optional<double> max_sim_time;
  std::string program;
  std::string html_dir;
  bool quiet = false;
  bool without_disturbances = false;
  bool resume = false;
};

// What the batch reads from a scenario before running it: its name and expected outcome.
batch::JobInfo describe(const batch::Job& job) {
  batch::JobInfo info{job.file.stem().string(), "goal_reached", ""};
  try {
    const executive::Scenario s = load(job.file, job.seed);
    info.scenario = s.name;
    const std::optional<executive::Expectations> expect = s.expect_for(job.executive);
    if (expect && expect->outcome) {
      info.expected_outcome = std::string(executive::to_string(*expect->outcome));
    }
  } catch (const std::exception& e) {
    info.expected_outcome.clear();
    info.load_error = e.what();
  }
  return info;
}

int run_batch_command(const BatchArgs& a) {
  load_domain_plugins(a.plugins);  // here too: describe() loads every scenario
  // A path that is not there is a mistake on the command line, not a failed run.
  for (const std::string& f : a.files) {
    if (!std::filesystem::exists(f)) {
      std::cerr << "pabt batch: " << f << ": no such file or folder\n";
      return kExitBadInput;
    }
  }
  const auto files = scenario_files(a.files);
  if (files.empty()) {
    std::cerr << "pabt batch: no scenario files found\n";
    return kExitBadInput;
  }
  const auto seeds = batch::parse_seed_range(a.seeds);
  const auto executives = batch::executives_for(a.executive);
  // The job list is built whole before sharding: bound it before it is built.
  const std::uint64_t per_file = executives.size();
  if (seeds.count() == 0 || seeds.count() > kMaxBatchRuns / per_file / files.size()) {
    std::cerr << "pabt batch: --seeds " << a.seeds << ": " << files.size() << " file(s) x "
              << (seeds.count() == 0 ? std::string("2^64") : std::to_string(seeds.count()))
              << " seeds x " << per_file << " executive(s) is more than " << kMaxBatchRuns
              << " runs, the most one batch takes (split the range over several batches)\n";
    return kExitBadInput;
  }
  const auto shard = batch::parse_shard(a.shard);
  auto jobs =
      batch::shard_jobs(batch::make_jobs(files, seeds, executives, a.without_disturbances), shard);
  if (a.resume && a.out == "-") {
    std::cerr << "pabt batch: --resume needs the results file: --out FILE\n";
    return kExitBadInput;
  }
  if (a.resume) {
    const std::size_t all = jobs.size();
    jobs = batch::jobs_not_in(jobs, batch::runs_in_results(a.out),
                              [](const batch::Job& job) { return describe(job).scenario; });
    if (!a.quiet) {
      std::cerr << "batch: resuming " << a.out << ": " << all - jobs.size() << " of " << all
                << " runs already there\n";
    }
  }

  std::ofstream file;
  std::ostream* out = &std::cout;
  if (a.out != "-") {
    file = a.resume ? batch::open_to_append(a.out) : open_output(a.out, "results");
    out = &file;
  }

  batch::BatchOptions options;
  options.program =
      a.program.empty() ? batch::current_executable() : std::filesystem::path(a.program);
  options.parallel = a.jobs;
  options.timeout_seconds = a.timeout;
  if (a.max_sim_time) {
    options.extra_run_args = {"--max-sim-time", executive::format_number(*a.max_sim_time)};
  }
  for (const std::string& plugin : a.plugins) {  // absolute: a child may start elsewhere
    options.extra_run_args.push_back("--domain-plugin");
    options.extra_run_args.push_back(std::filesystem::absolute(plugin).string());
  }
  FailedRunPages pages(a.html_dir);
  options.trace_dir = pages.trace_dir();
  batch::ProgressDisplay progress(stderr, batch::ProgressDisplay::mode_for(stderr, a.quiet));
  batch::BatchCallbacks callbacks;
  callbacks.describe = describe;
  bool write_failed = false;
  callbacks.on_result = [&](const batch::ResultLine& line) {
    *out << batch::to_json_line(line) << "\n";
    out->flush();  // a cluster job killed at its time limit keeps what it finished
    write_failed = write_failed || !*out;
    pages.on_result(line);
  };
  callbacks.on_progress = [&](const batch::BatchProgress& p) { progress.update(p); };
  const batch::BatchSummary s = batch::run_batch(jobs, options, callbacks);
  progress.finish();
  if (!a.quiet) {
    std::cerr << "batch: " << s.runs << " of " << jobs.size() << " runs written to " << a.out;
    if (s.missed > 0) std::cerr << ", " << s.missed << " missed their expected outcome";
    if (s.failed > 0) std::cerr << ", " << s.failed << " failed (see their \"error\")";
    std::cerr << "\n";
    if (!a.html_dir.empty()) {
      std::cerr << "batch: " << pages.pages()
                << " replay page(s) of runs that missed their goal in " << a.html_dir << "/\n";
    }
  }
  if (write_failed) {
    std::cerr << "pabt batch: " << a.out << ": cannot write the results\n";
    return kExitBadInput;
  }
  if (s.interrupted) {
    std::cerr << "pabt batch: interrupted; the results of the finished runs are kept\n";
    return kExitInterrupted;
  }
  return s.failed == 0 ? kExitOk : kExitNotReached;
}

}  // namespace

void add_batch_command(CLI::App& app, int& exit_code) {
  auto a = std::make_shared<BatchArgs>();
  CLI::App* cmd = app.add_subcommand(
      "batch", "Run scenarios over a range of seeds, in parallel, one JSON line per run");
  cmd->add_option("FILE", a->files, "Scenario files or folders (searched for *.yaml)")->required();
  cmd->add_option("--seeds", a->seeds, "Seeds A..B (both included), or one seed")->required();
  add_domain_plugin_option(*cmd, a->plugins);
  cmd->add_option("--executive", a->executive, "pabt, replan, or both (each seed with each)")
      ->check(CLI::IsMember({"pabt", "replan", "both"}))
      ->default_str("pabt");
  cmd->add_option("--jobs,-j", a->jobs, "Runs at once (default: the number of CPUs)")
      ->check(integer_in(1, kMaxParallelRuns));
  cmd->add_option("--shard", a->shard,
                  "I/N: run only jobs I, I+N, I+2N, ... of the ordered job list (0 <= I < N); "
                  "concatenated shard outputs are the whole batch")
      ->default_str("0/1");
  cmd->add_option("--out,-o", a->out, "Results file (JSON Lines; - for standard output)")
      ->required();
  cmd->add_option("--timeout", a->timeout,
                  "Wall-clock limit of one run in seconds; a run past it is killed and recorded "
                  "as failed")
      ->check(positive_up_to(executive::kMaxSimTimeLimit))
      ->default_str("600");
  cmd->add_option("--max-sim-time", a->max_sim_time,
                  "Simulated-time limit of every run (overrides the scenarios')")
      ->check(positive_up_to(executive::kMaxSimTimeLimit));
  cmd->add_option("--html-dir", a->html_dir,
                  "Write a replay page (see pabt replay) for every run that missed its goal here");
  cmd->add_option("--program", a->program,
                  "The pabt executable that runs each job (default: this one)");
  cmd->add_flag("--without-disturbances", a->without_disturbances,
                "Run every job as its undisturbed twin: events and faults left out, every draw "
                "kept (lines marked \"undisturbed\"; summarize pairs them with the disturbed "
                "runs)");
  cmd->add_flag("--resume", a->resume,
                "Skip the runs already in --out (same scenario, seed, executive and twin flag) "
                "and append the others");
  cmd->add_flag("--quiet,-q", a->quiet, "No progress on standard error");
  cmd->footer(
      "Each job runs as `pabt run FILE --seed S --executive E --report ...` in its own "
      "process. Job order: file by file (sorted), seed by seed, executive by executive; the "
      "output keeps that order whatever --jobs is.\nExit code: 0 every run gave a report "
      "(whatever its outcome), 1 some runs failed (a line with \"error\"), 2 bad input, 130 "
      "interrupted.");
  cmd->callback([a, &exit_code] { exit_code = guarded([&] { return run_batch_command(*a); }); });
}

}  // namespace pabt::cli
