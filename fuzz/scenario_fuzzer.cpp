// libFuzzer target: scenario file text -> executive::Scenario, through cli::load, the function
// `pabt validate` calls (goals checked against the manipulation domain's predicates, arm names
// against the robot's URDF, which the seeds name). The property, beyond "no sanitizer report,
// no crash, no hang": whatever the text, the loader either returns a Scenario or throws a
// ScenarioError whose message is located, "FILE:LINE:COL: message" or "FILE: message". Any
// other exception (std::bad_alloc, a filesystem_error, a WorldError that escaped) would reach
// the user as an unlocated "pabt: error: ..." and is reported as a crash.

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <optional>
#include <string>

#include "executive/cli/cli_support.hpp"
#include "executive/scenario_loader.hpp"
#include "fuzz/fuzz_files.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::filesystem::path file = pabt::fuzz::write_case("fuzz.yaml", data, size);
  try {
    (void)pabt::cli::load(file, std::nullopt);
  } catch (const pabt::executive::ScenarioError& e) {
    const std::string what = e.what();
    if (what.rfind(file.string() + ":", 0) != 0) {
      std::fprintf(stderr, "fuzz_scenario: an error that does not name the file: %s\n", e.what());
      std::abort();
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "fuzz_scenario: an unlocated error escaped the loader: %s\n", e.what());
    std::abort();
  }
  return 0;
}
