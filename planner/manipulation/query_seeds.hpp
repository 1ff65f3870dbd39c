#pragma once

// Seeds for the domain's sampling-based motion queries, in their own owner so that every
// planner of the domain (routes, arm paths) draws from one sequence and a run repeats exactly.

#include <cstdint>

namespace pabt::planner::manipulation {

/// A seed per motion query: the domain seed mixed with a running counter, so queries differ
/// from each other but a run repeats exactly.
class QuerySeeds {
 public:
  explicit QuerySeeds(std::uint64_t domain_seed) : domain_seed_(domain_seed) {}

  std::uint32_t next() {
    // SplitMix64 of (domain seed, counter): well spread, never 0.
    std::uint64_t z = domain_seed_ + 0x9e3779b97f4a7c15ULL * (++counter_);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
    z ^= z >> 31;
    return static_cast<std::uint32_t>(z | 1u);
  }

 private:
  std::uint64_t domain_seed_;
  std::uint32_t counter_ = 0;
};

}  // namespace pabt::planner::manipulation
