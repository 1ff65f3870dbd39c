#include "executive/batch/job_list.hpp"

#include <charconv>
#include <stdexcept>

namespace pabt::batch {

namespace {

// The whole of `text` as an unsigned integer, or throws naming `what`.
template <typename T>
T parse_unsigned(std::string_view text, const std::string& what) {
  T value{};
  const char* end = text.data() + text.size();
  const auto [ptr, ec] = std::from_chars(text.data(), end, value);
  if (text.empty() || ec != std::errc() || ptr != end) {
    throw std::invalid_argument(what + ": expected a non-negative integer, got '" +
                                std::string(text) + "'");
  }
  return value;
}

}  // namespace

SeedRange parse_seed_range(const std::string& text) {
  const auto dots = text.find("..");
  if (dots == std::string::npos) {
    const auto seed = parse_unsigned<std::uint64_t>(text, "--seeds");
    return {seed, seed};
  }
  const std::string_view all(text);
  const SeedRange r{parse_unsigned<std::uint64_t>(all.substr(0, dots), "--seeds"),
                    parse_unsigned<std::uint64_t>(all.substr(dots + 2), "--seeds")};
  if (r.first > r.last) {
    throw std::invalid_argument("--seeds: the first seed is above the last in '" + text + "'");
  }
  return r;
}

Shard parse_shard(const std::string& text) {
  const auto slash = text.find('/');
  if (slash == std::string::npos) {
    throw std::invalid_argument("--shard: expected I/N (e.g. 0/4), got '" + text + "'");
  }
  const std::string_view all(text);
  const Shard s{parse_unsigned<std::size_t>(all.substr(0, slash), "--shard"),
                parse_unsigned<std::size_t>(all.substr(slash + 1), "--shard")};
  if (s.count == 0 || s.index >= s.count) {
    throw std::invalid_argument("--shard: I/N needs 0 <= I < N, got '" + text + "'");
  }
  return s;
}

std::vector<std::string> executives_for(const std::string& choice) {
  if (choice == "pabt" || choice == "replan") return {choice};
  if (choice == "both") return {"pabt", "replan"};
  throw std::invalid_argument("--executive: expected pabt, replan or both, got '" + choice + "'");
}

std::vector<Job> make_jobs(const std::vector<std::filesystem::path>& files, SeedRange seeds,
                           const std::vector<std::string>& executives, bool undisturbed) {
  std::vector<Job> jobs;
  for (const auto& file : files) {
    // Up to `last` inclusive, without overflowing when `last` is the largest seed.
    for (std::uint64_t seed = seeds.first;; ++seed) {
      for (const std::string& e : executives)
        jobs.push_back({jobs.size(), file, seed, e, undisturbed});
      if (seed == seeds.last) break;
    }
  }
  return jobs;
}

std::vector<Job> shard_jobs(const std::vector<Job>& jobs, Shard shard) {
  std::vector<Job> mine;
  for (const Job& j : jobs) {
    if (j.index % shard.count == shard.index) mine.push_back(j);
  }
  return mine;
}

}  // namespace pabt::batch
