// The run-time property (label `property`): every scenario that the loader accepts runs to a
// named outcome, and every scenario it does not accept is refused with a located message.
// The scenarios are the library's small ones with their numbers mutated (seeded: the same
// mutations on every machine), each run with a short simulated-time limit. A hang shows as
// the CTest timeout, a crash as the test process dying; an unlocated refusal fails the test.

#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <optional>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include <yaml-cpp/yaml.h>

#include "executive/cli/cli_support.hpp"
#include "executive/executive.hpp"
#include "executive/run_watchdog.hpp"
#include "executive/scenario_loader.hpp"
#include "world/world_error.hpp"

namespace pabt::executive {
namespace {

namespace fs = std::filesystem;

constexpr int kMutationsPerScenario = 50;
constexpr double kMaxSimTime = 1.0;  // as `pabt run --max-sim-time 1`

std::optional<double> as_number(const YAML::Node& n) {
  if (!n.IsScalar() || n.Tag() != "?") return std::nullopt;  // plain scalars only
  const std::string& text = n.Scalar();
  char* end = nullptr;
  const double v = std::strtod(text.c_str(), &end);
  if (text.empty() || end != text.c_str() + text.size() || !std::isfinite(v)) return std::nullopt;
  return v;
}

void collect_numbers(YAML::Node n, std::vector<YAML::Node>& out) {
  if (n.IsMap()) {
    for (auto it = n.begin(); it != n.end(); ++it)
      collect_numbers(it->second, out);
  } else if (n.IsSequence()) {
    for (std::size_t i = 0; i < n.size(); ++i)
      collect_numbers(n[i], out);
  } else if (as_number(n)) {
    out.push_back(n);
  }
}

std::string number_text(double v) {
  std::ostringstream s;
  s.precision(12);
  s << v;
  return s.str();
}

// One mutated copy of a scenario's YAML: one to three of its numbers scaled, negated, zeroed
// or shifted, and sometimes the physics or the control rate set to a value from tiny to huge.
// Returns the YAML text and a description of what changed.
std::pair<std::string, std::string> mutate(const std::string& text, std::mt19937_64& rng) {
  YAML::Node root = YAML::Load(text);
  std::vector<YAML::Node> numbers;
  collect_numbers(root, numbers);
  const double factors[] = {0.0, 0.5, 2.0, 10.0, 1e-3, 1e3, -1.0, 1e6, 1e-9, 1.1};
  const double rates[] = {1e-9, 0.5, 4.0, 24.0, 120.0, 240.0, 1000.0, 1e4, 1e6, 1e300};
  std::string what;
  const std::size_t changes = 1 + rng() % 3;
  for (std::size_t c = 0; c < changes && !numbers.empty(); ++c) {
    YAML::Node n = numbers[rng() % numbers.size()];
    const double old = *as_number(n);
    const double factor = factors[rng() % std::size(factors)];
    const double v = factor == 1.1 ? old + 0.1 : old * factor;
    what += " " + n.Scalar() + "->" + number_text(v);
    n = number_text(v);
  }
  if (rng() % 4 == 0) {
    const double r = rates[rng() % std::size(rates)];
    root["physics"]["step_hz"] = number_text(r);
    what += " physics.step_hz=" + number_text(r);
  }
  if (rng() % 4 == 0) {
    const double r = rates[rng() % std::size(rates)];
    root["limits"]["tick_hz"] = number_text(r);
    what += " limits.tick_hz=" + number_text(r);
  }
  YAML::Emitter out;
  out << root;
  return {out.c_str(), what};
}

std::string read_text(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

class MutatedScenarios : public ::testing::TestWithParam<const char*> {};

TEST_P(MutatedScenarios, RunToANamedOutcomeOrAreRefusedWithAPlace) {
  const std::string name = GetParam();
  const fs::path source = fs::path(PABT_SOURCE_DIR) / "scenarios" / (name + ".yaml");
  const std::string text = read_text(source);
  // The mutated files live beside a link to the library's robots, as `robots/...` says.
  const fs::path dir =
      fs::temp_directory_path() / ("pabt_run_property_" + name + "_" + std::to_string(getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  fs::create_directory_symlink(source.parent_path() / "robots", dir / "robots");

  std::uint64_t seed = 0;  // from the name: the same mutations with any standard library
  for (const char c : name)
    seed = seed * 131 + static_cast<unsigned char>(c);
  std::mt19937_64 rng(seed);
  int ran = 0, refused = 0, refused_at_run = 0;
  for (int i = 0; i < kMutationsPerScenario; ++i) {
    const auto [yaml, what] = mutate(text, rng);
    const fs::path file = dir / (name + "_" + std::to_string(i) + ".yaml");
    std::ofstream(file, std::ios::binary) << yaml;
    SCOPED_TRACE(file.string() + ":" + what);
    std::optional<Scenario> s;
    try {
      s = cli::load(file, std::nullopt);
    } catch (const ScenarioError& e) {
      EXPECT_EQ(std::string(e.what()).rfind(file.string() + ":", 0), 0u) << e.what();
      ++refused;
      continue;
    }
    RunOptions options;
    options.max_sim_time = kMaxSimTime;
    try {
      Executive exec(*s, options);
      const RunReport r = exec.run();
      // The run ends at the first tick at or past the limit: within one tick's step of it.
      const double tick =
          steps_per_tick(s->limits.tick_hz, s->world.physics.step_hz) / s->world.physics.step_hz;
      EXPECT_LE(r.sim_time, kMaxSimTime + tick * (1 + 1e-9)) << "the run went past its limit";
      ++ran;
    } catch (const ScenarioError& e) {
      // The run loop's own refusal (run_watchdog.hpp): it names the file.
      EXPECT_EQ(std::string(e.what()).rfind(file.string() + ":", 0), 0u) << e.what();
      ++refused_at_run;
    } catch (const world::WorldError& e) {
      // A scene the world cannot build: `pabt run` prints it with the part at fault.
      EXPECT_FALSE(std::string(e.what()).empty());
      ++refused_at_run;
    }
    fs::remove(file);
  }
  fs::remove_all(dir);
  RecordProperty("ran", ran);
  RecordProperty("refused_by_loader", refused);
  RecordProperty("refused_at_run", refused_at_run);
  std::cout << name << ": " << ran << " ran to an outcome, " << refused
            << " refused by the loader, " << refused_at_run << " refused at run time\n";
}

INSTANTIATE_TEST_SUITE_P(Library, MutatedScenarios,
                         ::testing::Values("unachievable", "slip", "grasp_failure", "arm_failure",
                                           "object_taken", "example_1_1"));

}  // namespace
}  // namespace pabt::executive
