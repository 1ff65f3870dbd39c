// No input crashes, hangs or throws anything but ScenarioError: truncations of a valid file at
// every line (and mid-line), and random edits of it.

#include <gtest/gtest.h>

#include <random>

#include "executive/scenario_loader.hpp"
#include "scenario_test_support.hpp"

namespace pabt::executive {
namespace {

using testing::data_path;
using testing::read_text;
using testing::TempDir;
using testing::test_options;

enum class Result { Loaded, ScenarioErrorThrown };

// Loads `text` as a scenario next to a copy of the robot URDF (so that the relative path in
// the file resolves and loading gets past the robot). Any other exception fails the test.
class Sandbox {
 public:
  explicit Sandbox(const std::string& name) : dir_(name) {
    dir_.write("robots/tiny.urdf", read_text(data_path("robots/tiny.urdf")));
  }
  Result load(const std::string& text, const std::string& what) {
    const auto file = dir_.write("good/case.yaml", text);
    try {
      load_scenario(file, test_options());
      return Result::Loaded;
    } catch (const ScenarioError& e) {
      EXPECT_EQ(std::string(e.what()).rfind(file.string(), 0), 0u) << what << ": " << e.what();
      EXPECT_EQ(std::string(e.what()).find('\n'), std::string::npos) << what;
      return Result::ScenarioErrorThrown;
    } catch (const std::exception& e) {
      ADD_FAILURE() << what << ": not a ScenarioError: " << e.what();
    } catch (...) {
      ADD_FAILURE() << what << ": not a std::exception";
    }
    return Result::ScenarioErrorThrown;
  }

 private:
  TempDir dir_;
};

std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> lines;
  std::size_t start = 0;
  while (start < text.size()) {
    const std::size_t end = text.find('\n', start);
    lines.push_back(text.substr(start, end == std::string::npos ? end : end + 1 - start));
    if (end == std::string::npos) break;
    start = end + 1;
  }
  return lines;
}

TEST(Robustness, TruncatedAtEveryLineLoadsOrFailsCleanly) {
  const std::string complete = read_text(data_path("good/complete.yaml"));
  const std::vector<std::string> lines = lines_of(complete);
  ASSERT_GT(lines.size(), 100u);
  Sandbox sandbox("truncated");
  std::size_t loaded = 0, rejected = 0;
  std::string prefix;
  for (std::size_t n = 0; n <= lines.size(); ++n) {
    const std::string what = "first " + std::to_string(n) + " lines";
    (sandbox.load(prefix, what) == Result::Loaded ? loaded : rejected)++;
    if (n == lines.size()) break;
    // Also cut inside the next line, which leaves keys and flow lists half-written.
    const std::string& next = lines[n];
    sandbox.load(prefix + next.substr(0, next.size() / 2), what + " and half a line");
    prefix += next;
  }
  EXPECT_EQ(prefix, complete);
  // The whole file loads; without its goals (at the end) nothing does.
  EXPECT_GE(loaded, 1u);
  EXPECT_GT(rejected, lines.size() / 2);
}

TEST(Robustness, RandomEditsLoadOrFailCleanly) {
  const std::string complete = read_text(data_path("good/complete.yaml"));
  const std::string alphabet = "[]{}:,-&*!|>'\"#\n\t 0.9ax_(";
  std::mt19937 random(2024);  // fixed: the same edits on every run
  Sandbox sandbox("edited");
  for (int round = 0; round < 400; ++round) {
    std::string text = complete;
    const int edits = 1 + static_cast<int>(random() % 3);
    for (int e = 0; e < edits; ++e) {
      const std::size_t at = random() % text.size();
      switch (random() % 3) {
        case 0:
          text.erase(at, 1 + random() % 8);
          break;
        case 1:
          text.insert(at, 1, alphabet[random() % alphabet.size()]);
          break;
        default:
          text[at] = alphabet[random() % alphabet.size()];
          break;
      }
    }
    sandbox.load(text, "edit round " + std::to_string(round));
  }
}

// The error of loading `text`, or "" when it loads.
std::string error_of(const std::string& name, const std::string& text) {
  TempDir dir(name);
  dir.write("robots/tiny.urdf", read_text(data_path("robots/tiny.urdf")));
  const auto file = dir.write("good/case.yaml", text);
  try {
    load_scenario(file, test_options());
  } catch (const ScenarioError& e) {
    return std::string(e.what()).substr(file.string().size());
  }
  return "";
}

const std::string kHeader = "robot: {urdf: ../robots/tiny.urdf}\ngoals: [battery_ok]\n";

TEST(Robustness, AListLongerThanTheLimitIsRefusedAtTheList) {
  // 10 MB of waypoints took 1.3 GB to validate; the list is refused before it is read.
  std::string waypoints;
  for (int i = 0; i <= 10000; ++i)
    waypoints += std::string(i == 0 ? "" : ", ") + "[" + std::to_string(i % 7) + ", 0, 0.1]";
  EXPECT_EQ(
      error_of("long_list", kHeader + "movers:\n  - {name: m, waypoints: [" + waypoints + "]}\n"),
      ":4:26: waypoints: a list of 10001 items; at most 10000 are supported");
}

TEST(Robustness, AFileLargerThanTheLimitIsRefusedBeforeItIsParsed) {
  const std::string comment = "# " + std::string(1000, 'x') + "\n";
  std::string text = kHeader;
  while (text.size() <= (1u << 20))
    text += comment;
  EXPECT_EQ(error_of("large_file", text), ": the file has " + std::to_string(text.size()) +
                                              " bytes; a scenario file has at most 1048576");
}

TEST(Robustness, ANulByteInAMessageDoesNotEndIt) {
  // what() is read up to the first NUL: the message went on no further than the name.
  EXPECT_EQ(
      error_of("nul", kHeader + "objects:\n  - {name: \"cu\\0be\", position: [0, 0, 0.05]}\n"),
      ":4:12: name: 'cu\\0be' is not a valid name: use letters, digits, '_', '-' and '.'");
  EXPECT_EQ(error_of("raw_nul", kHeader + "objects:\n  - {name: cube, mass: \"1" +
                                    std::string(1, '\0') + "5\"}\n"),
            ":4:24: mass: expected a number, got the string \"1\\05\"");
}

}  // namespace
}  // namespace pabt::executive
