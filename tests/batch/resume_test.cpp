#include "executive/batch/resume.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>

namespace pabt::batch {
namespace {

namespace fs = std::filesystem;

class Resume : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("pabt_resume_test_" + std::to_string(getpid()));
    fs::create_directories(dir_);
    results_ = dir_ / "results.jsonl";
  }
  void TearDown() override { fs::remove_all(dir_); }

  static std::string line(const std::string& scenario, std::uint64_t seed,
                          const std::string& executive, bool undisturbed = false) {
    ResultLine l = result_from_error({0, scenario + ".yaml", seed, executive, undisturbed},
                                     scenario, "goal_reached", "timed out after 1 s (killed)", 1);
    return to_json_line(l);
  }
  void write(const std::string& text) { std::ofstream(results_, std::ios::binary) << text; }
  std::string text() const {
    std::ifstream in(results_, std::ios::binary);
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
  }

  fs::path dir_, results_;
};

TEST_F(Resume, AMissingFileHoldsNoRun) {
  EXPECT_TRUE(runs_in_results(results_).empty());
  EXPECT_FALSE(fs::exists(results_));
}

TEST_F(Resume, KeysAreScenarioSeedExecutiveAndTwinFlag) {
  write(line("slip", 1, "pabt") + "\n" + line("slip", 1, "replan") + "\n\n" +
        line("slip", 2, "pabt", true) + "\n");
  const auto runs = runs_in_results(results_);
  EXPECT_EQ(runs.size(), 3u);
  EXPECT_TRUE(runs.contains({"slip", 1, "pabt", false}));
  EXPECT_TRUE(runs.contains({"slip", 1, "replan", false}));
  EXPECT_TRUE(runs.contains({"slip", 2, "pabt", true}));
  EXPECT_FALSE(runs.contains({"slip", 2, "pabt", false}));  // its twin ran, not it

  const std::vector<Job> jobs = {{0, "a/slip.yaml", 1, "pabt"},
                                 {1, "a/slip.yaml", 2, "pabt"},
                                 {2, "a/slip.yaml", 2, "pabt", true},
                                 {3, "a/slip.yaml", 3, "replan"}};
  const auto left = jobs_not_in(jobs, runs, [](const Job&) { return std::string("slip"); });
  ASSERT_EQ(left.size(), 2u);
  EXPECT_EQ(left[0].index, 1u);
  EXPECT_EQ(left[1].index, 3u);
}

TEST_F(Resume, ATornLastLineIsCutOffAndItsRunRunsAgain) {
  const std::string whole = line("slip", 1, "pabt") + "\n";
  const std::string torn = line("slip", 2, "pabt").substr(0, 40);
  write(whole + torn);
  const auto runs = runs_in_results(results_);
  EXPECT_EQ(runs.size(), 1u);
  EXPECT_EQ(text(), whole);
  auto out = open_to_append(results_);
  out << line("slip", 2, "pabt") << "\n";
  out.close();
  EXPECT_EQ(runs_in_results(results_).size(), 2u);
}

TEST_F(Resume, AnyOtherBadLineIsRefusedWithItsLineNumber) {
  write(line("slip", 1, "pabt") + "\n{\"job\": 1}\n" + line("slip", 2, "pabt") + "\n");
  try {
    runs_in_results(results_);
    FAIL() << "accepted a line that is not a result line";
  } catch (const std::runtime_error& e) {
    EXPECT_EQ(std::string(e.what()).rfind(results_.string() + ":2: not a result line (", 0), 0u)
        << e.what();
  }
}

}  // namespace
}  // namespace pabt::batch
