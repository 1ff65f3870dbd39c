#pragma once

// The jobs of a batch: every (scenario file, seed, executive) to run, in one fixed order, and
// the shards that spread them over machines.

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace pabt::batch {

/// One run of the batch. `index` is its place in the whole ordered job list (not in a shard),
/// so that every shard numbers its jobs the same way and merged shards can be put back in
/// order.
struct Job {
  std::size_t index = 0;
  std::filesystem::path file;
  std::uint64_t seed = 0;
  std::string executive;  ///< "pabt" or "replan"
  /// Run with the scenario's events and faults left out (`pabt run --without-disturbances`).
  bool undisturbed = false;
};

/// Seeds `first..last`, both included.
struct SeedRange {
  std::uint64_t first = 0;
  std::uint64_t last = 0;
  std::uint64_t count() const { return last - first + 1; }
};

/// Parses `A..B` (A <= B) or a single seed `A`. Throws std::invalid_argument with a message.
SeedRange parse_seed_range(const std::string& text);

/// `--shard I/N`: this machine takes jobs I, I+N, I+2N, ... (0 <= I < N).
struct Shard {
  std::size_t index = 0;
  std::size_t count = 1;
};

/// Parses `I/N`. Throws std::invalid_argument with a message.
Shard parse_shard(const std::string& text);

/// The executives a `--executive` value stands for: "pabt", "replan", or "both" (pabt first).
/// Throws std::invalid_argument for anything else.
std::vector<std::string> executives_for(const std::string& choice);

/// Every job, file by file (in the order given), then seed by seed, then executive by
/// executive: so the two executives' runs of one seed are neighbours, and a shard gets a share
/// of every file. `undisturbed` makes every job an undisturbed twin.
std::vector<Job> make_jobs(const std::vector<std::filesystem::path>& files, SeedRange seeds,
                           const std::vector<std::string>& executives, bool undisturbed = false);

/// The jobs of one shard, in order: those whose index is `shard.index` modulo `shard.count`.
/// The shards of one job list partition it.
std::vector<Job> shard_jobs(const std::vector<Job>& jobs, Shard shard);

}  // namespace pabt::batch
