#include "executive/batch/job_list.hpp"

#include <gtest/gtest.h>

#include <set>
#include <stdexcept>

namespace pabt::batch {
namespace {

std::vector<Job> three_by_three() {
  return make_jobs({"a.yaml", "b.yaml", "c.yaml"}, {4, 6}, {"pabt", "replan"});
}

TEST(JobList, FileThenSeedThenExecutive) {
  const auto jobs = three_by_three();
  ASSERT_EQ(jobs.size(), 18u);
  EXPECT_EQ(jobs[0].file, "a.yaml");
  EXPECT_EQ(jobs[0].seed, 4u);
  EXPECT_EQ(jobs[0].executive, "pabt");
  EXPECT_EQ(jobs[1].executive, "replan");  // both executives of one seed are neighbours
  EXPECT_EQ(jobs[1].seed, 4u);
  EXPECT_EQ(jobs[2].seed, 5u);
  EXPECT_EQ(jobs[6].file, "b.yaml");
  EXPECT_EQ(jobs[17].file, "c.yaml");
  EXPECT_EQ(jobs[17].seed, 6u);
  EXPECT_EQ(jobs[17].executive, "replan");
  for (std::size_t i = 0; i < jobs.size(); ++i)
    EXPECT_EQ(jobs[i].index, i);
}

TEST(JobList, UndisturbedTwinsAreMarkedJobByJob) {
  for (const Job& j : three_by_three())
    EXPECT_FALSE(j.undisturbed);
  const auto twins = make_jobs({"a.yaml"}, {1, 2}, {"pabt", "replan"}, /*undisturbed=*/true);
  ASSERT_EQ(twins.size(), 4u);
  for (const Job& j : twins)
    EXPECT_TRUE(j.undisturbed);
}

TEST(JobList, ShardsPartitionTheJobsAndKeepTheirIndices) {
  const auto jobs = three_by_three();
  for (std::size_t n = 1; n <= 5; ++n) {
    std::multiset<std::size_t> seen;
    for (std::size_t i = 0; i < n; ++i) {
      const auto shard = shard_jobs(jobs, {i, n});
      for (std::size_t k = 0; k < shard.size(); ++k) {
        EXPECT_EQ(shard[k].index % n, i);
        if (k > 0) {
          EXPECT_LT(shard[k - 1].index, shard[k].index);  // in job order
        }
        const Job& whole = jobs[shard[k].index];
        EXPECT_EQ(shard[k].file, whole.file);
        EXPECT_EQ(shard[k].seed, whole.seed);
        EXPECT_EQ(shard[k].executive, whole.executive);
        seen.insert(shard[k].index);
      }
    }
    ASSERT_EQ(seen.size(), jobs.size()) << n << " shards";
    for (std::size_t i = 0; i < jobs.size(); ++i)
      EXPECT_EQ(seen.count(i), 1u) << "job " << i << " with " << n << " shards";
  }
}

TEST(JobList, MoreShardsThanJobsLeavesSomeEmpty) {
  const auto jobs = make_jobs({"a.yaml"}, {1, 2}, {"pabt"});
  EXPECT_EQ(shard_jobs(jobs, {1, 4}).size(), 1u);
  EXPECT_TRUE(shard_jobs(jobs, {3, 4}).empty());
}

TEST(JobList, ParsesSeedRanges) {
  EXPECT_EQ(parse_seed_range("1..50").first, 1u);
  EXPECT_EQ(parse_seed_range("1..50").last, 50u);
  EXPECT_EQ(parse_seed_range("7").count(), 1u);
  EXPECT_EQ(parse_seed_range("0..0").count(), 1u);
  for (const char* bad : {"", "..", "1..", "..5", "5..1", "a..b", "1...3", "-1..2", "1..2x"})
    EXPECT_THROW(parse_seed_range(bad), std::invalid_argument) << bad;
}

TEST(JobList, TheLargestSeedEndsTheRange) {
  const std::uint64_t top = ~std::uint64_t{0};
  const auto jobs = make_jobs({"a.yaml"}, {top - 1, top}, {"pabt"});
  ASSERT_EQ(jobs.size(), 2u);
  EXPECT_EQ(jobs[1].seed, top);
}

TEST(JobList, ParsesShards) {
  EXPECT_EQ(parse_shard("0/1").count, 1u);
  EXPECT_EQ(parse_shard("3/4").index, 3u);
  for (const char* bad : {"", "1", "4/4", "0/0", "a/2", "1/2/3", "-1/2"})
    EXPECT_THROW(parse_shard(bad), std::invalid_argument) << bad;
}

TEST(JobList, ExecutiveChoices) {
  EXPECT_EQ(executives_for("both"), (std::vector<std::string>{"pabt", "replan"}));
  EXPECT_EQ(executives_for("replan"), (std::vector<std::string>{"replan"}));
  EXPECT_THROW(executives_for("bt"), std::invalid_argument);
}

}  // namespace
}  // namespace pabt::batch
